/* Fuzz harness of the MATLAB record reader (sw_record_read_mat) on arbitrary bytes.
 * libmatio reads paths, so each input is written to a file in a private temporary
 * folder and read from there, as ingest would. The input's last byte also chooses
 * the layout (struct fields or top-level variables; the rate from a scalar, a time
 * vector or the layout; a start or none: see layout_for), so a seed file of
 * corpus/mat/ is a MAT file with one control byte appended (MAT readers ignore
 * trailing bytes: v5 finds its variables before them, HDF5 files may be longer than
 * their data). Every record the reader hands out is checked against what sw_io.h
 * promises of it. */
#define _POSIX_C_SOURCE 200809L /* mkdtemp */

#include <hdf5.h>
#include <math.h>
#include <string.h>
#include <unistd.h>

#include "fuzz.h"
#include "sw_io.h"

int LLVMFuzzerInitialize(int *argc, char ***argv) {
  (void)argc;
  (void)argv;
  /* as the CLI does at start-up: v7.3 files are read by libhdf5 */
  H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
  fuzz_input_init("mat", "input.mat");
  return 0;
}

/* The layout of control byte c: bit 0 top-level variables (else fields of struct
 * rec); bits 1-2 the rate: 0 variable fs, 1 time vector t, 2 the declared 1000 Hz, 3
 * fs and the field names one level deeper (rec.x.data); bit 3 a start variable. The
 * seeds' control bytes: README of corpus/mat. */
static void layout_for(unsigned c, sw_mat_layout_t *l) {
  memset(l, 0, sizeof *l);
  unsigned rate = (c >> 1) & 3;
  const char *p = c & 1 ? "" : rate == 3 ? "rec.x." : "rec.";
  snprintf(l->labels, sizeof l->labels, "%slabels", p);
  snprintf(l->data, sizeof l->data, "%sdata", p);
  if (rate == 0 || rate == 3) snprintf(l->rate, sizeof l->rate, "%sfs", p);
  if (rate == 1) snprintf(l->time, sizeof l->time, "%st", p);
  if (rate == 2) l->rate_hz = 1000.0;
  if (c & 8) snprintf(l->start, sizeof l->start, "%sstart", p);
}

static void check_record(const sw_record_t *r, const sw_mat_layout_t *l) {
  FUZZ_ASSERT(r->n_channels >= 1 && r->n_channels <= SW_RECORD_MAX_CHANNELS, "%zu channels", r->n_channels);
  FUZZ_ASSERT(r->n_samples >= 1 && r->n_samples <= SW_RECORD_MAX_SAMPLES, "%zu samples", r->n_samples);
  FUZZ_ASSERT(r->n_channels * r->n_samples <= SW_RECORD_MAX_VALUES, "values");
  FUZZ_ASSERT(r->rate_hz >= SW_HDF5_RATE_MIN_HZ && r->rate_hz <= SW_HDF5_RATE_MAX_HZ, "rate %g", r->rate_hz);
  FUZZ_ASSERT(l->rate[0] || l->time[0] || r->rate_hz == l->rate_hz, "rate %g, declared %g", r->rate_hz,
              l->rate_hz);
  FUZZ_ASSERT(!r->bridge[0] && !r->passage[0] && !r->train[0] && r->span == 0, "header fields set");
  FUZZ_ASSERT(isnan(r->speed_mps) && isnan(r->temperature_c), "speed or temperature set");
  long long t;
  if (l->start[0])
    FUZZ_ASSERT(sw_time_parse_utc(NULL, r->start_utc, &t, NULL) == SW_OK && strlen(r->start_utc) == 20,
                "start '%s'", r->start_utc);
  else
    FUZZ_ASSERT(r->start_utc[0] == '\0', "start '%s' without a start variable", r->start_utc);
  for (size_t c = 0; c < r->n_channels; c++) {
    FUZZ_ASSERT(memchr(r->channel[c], '\0', SW_ID_MAX) && r->channel[c][0], "label %zu", c);
    FUZZ_ASSERT(r->kind[c] == SW_KIND_STRAIN, "kind of %zu", c);
    for (const unsigned char *p = (const unsigned char *)r->channel[c]; *p; p++)
      FUZZ_ASSERT(*p >= 0x20 && *p != 0x7f, "label '%s' has a control character", r->channel[c]);
    for (size_t k = 0; k < c; k++)
      FUZZ_ASSERT(strcmp(r->channel[c], r->channel[k]) != 0, "label '%s' twice", r->channel[c]);
  }
  for (size_t i = 0; i < r->n_channels * r->n_samples; i++)
    FUZZ_ASSERT(isfinite(r->ue[i]), "sample %zu is %g", i, r->ue[i]);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  const char *path = fuzz_input_path();
  fuzz_input_write("mat", data, size);
  sw_mat_layout_t l;
  layout_for(size ? data[size - 1] : 0, &l);
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  ctx.log = NULL;
  sw_record_t *r = NULL;
  sw_status_t st = sw_record_read_mat(&ctx, path, &l, &r);
  if (fuzz_verbose())
    fprintf(stderr, "fuzz_mat: layout %s/%s/%s%s%g/%s: %s\n", l.labels, l.data, l.rate, l.time, l.rate_hz,
            l.start, st == SW_OK ? "a record" : ctx.msg);
  if (st == SW_OK) {
    FUZZ_ASSERT(r != NULL, "SW_OK without a record");
    check_record(r, &l);
  } else {
    FUZZ_ASSERT(r == NULL, "a record with status %d", (int)st);
    FUZZ_ASSERT(st == SW_EDATA || st == SW_ENOMEM, "status %d (%s)", (int)st, ctx.msg);
    FUZZ_ASSERT(strncmp(ctx.msg, path, strlen(path)) == 0, "message does not name the file: %s", ctx.msg);
  }
  sw_record_destroy(r);
  return 0;
}
