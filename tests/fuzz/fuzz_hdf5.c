/* Fuzz harness of the HDF5 record reader (sw_record_read_hdf5) on arbitrary bytes.
 * The reader takes a path (ingest hands it files), so each input is written to a
 * file in a private temporary folder and read from there, as ingest would. Every
 * record the reader hands out is checked against what sw_io.h promises of it. */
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
  /* as the CLI does at start-up: the reader turns HDF5 errors into messages */
  H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
  fuzz_input_init("hdf5", "input.h5");
  return 0;
}

typedef struct seen {
  size_t groups, records;
} seen_t;

static sw_status_t sink(void *user, const char *source, const char *group, const sw_record_t *r,
                        sw_status_t st, const char *reason) {
  seen_t *s = user;
  const char *path = fuzz_input_path();
  s->groups++;
  if (fuzz_verbose()) fprintf(stderr, "fuzz_hdf5: group %s: %s\n", group, st == SW_OK ? "a record" : reason);
  FUZZ_ASSERT(strcmp(source, path) == 0, "source '%s'", source);
  /* a damaged link table can list a link without a name: refused like any broken group */
  FUZZ_ASSERT(group && (group[0] || st != SW_OK), "a record from a group without a name");
  if (st != SW_OK) {
    FUZZ_ASSERT(r == NULL, "a record with status %d", (int)st);
    FUZZ_ASSERT(st == SW_EDATA, "status %d (%s)", (int)st, reason);
    FUZZ_ASSERT(strncmp(reason, path, strlen(path)) == 0, "reason does not name the file: %s", reason);
    return SW_OK;
  }
  s->records++;
  FUZZ_ASSERT(r && r->n_channels >= 1 && r->n_channels <= SW_HDF5_MAX_CHANNELS, "channels");
  FUZZ_ASSERT(r->n_samples >= 1 && r->n_samples <= SW_HDF5_MAX_SAMPLES, "%zu samples", r->n_samples);
  FUZZ_ASSERT(r->rate_hz >= SW_HDF5_RATE_MIN_HZ && r->rate_hz <= SW_HDF5_RATE_MAX_HZ, "rate %g", r->rate_hz);
  FUZZ_ASSERT(r->span >= 1 && r->bridge[0] && r->passage[0], "header");
  FUZZ_ASSERT(isnan(r->speed_mps) || (r->speed_mps > 0 && r->speed_mps <= SW_HDF5_SPEED_MAX_MPS), "speed %g",
              r->speed_mps);
  for (size_t c = 0; c < r->n_channels; c++)
    for (size_t k = 0; k < c; k++)
      FUZZ_ASSERT(strcmp(r->channel[c], r->channel[k]) != 0, "channel '%s' twice", r->channel[c]);
  for (size_t i = 0; i < r->n_channels * r->n_samples; i++)
    FUZZ_ASSERT(isfinite(r->ue[i]), "sample %zu is %g", i, r->ue[i]);
  return SW_OK;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  const char *path = fuzz_input_path();
  fuzz_input_write("hdf5", data, size);
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  ctx.log = NULL;
  seen_t s = {0, 0};
  sw_status_t st = sw_record_read_hdf5(&ctx, path, sink, &s);
  if (fuzz_verbose())
    fprintf(stderr, "fuzz_hdf5: %zu groups, %zu records: %s\n", s.groups, s.records,
            st == SW_OK ? "read" : ctx.msg);
  if (st != SW_OK) {
    FUZZ_ASSERT(st == SW_EDATA || st == SW_ENOMEM, "status %d (%s)", (int)st, ctx.msg);
    FUZZ_ASSERT(strncmp(ctx.msg, path, strlen(path)) == 0, "message does not name the file: %s", ctx.msg);
  }
  /* every handle closed on every path (hdf5.c): none of this file is left open */
  FUZZ_ASSERT(H5Fget_obj_count(H5F_OBJ_ALL, H5F_OBJ_ALL) == 0, "%lld HDF5 objects left open",
              (long long)H5Fget_obj_count(H5F_OBJ_ALL, H5F_OBJ_ALL));
  return 0;
}
