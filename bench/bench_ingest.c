/* Ingest benchmark: a 200-passage period (preset, 32 sensors, 40 s at 400 Hz) is
 * simulated into a temporary folder as CSV records and as HDF5 files, then ingested
 * into a fresh archive with features, on one and on two workers. Then the CSV
 * reader alone (sw_record_parse_csv, files in memory, one core): the records as
 * written, and the first 20 rewritten as a monitoring export (tab-separated, date
 * and time columns day first with milliseconds at +08:00, strain in m/m as
 * "G01 (m/m)" with exponents, an ignored column, CRLF). Prints MB/s and
 * passages/s; asserts nothing. The preset counts two fatigue details at ingest; the
 * CSV ingest on one core is run once more without them, for their cost. Usage:
 * bench_ingest [PASSAGES] */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include <hdf5.h>

#include "sw_assess.h"
#include "sw_pipeline.h"
#include "sw_sim.h"

/* Parses n files of size len[i] at data[i] with dialect d, best of 3 rounds; MB/s. */
static double parse_mbps(sw_ctx_t *ctx, char **data, const size_t *len, size_t n, const sw_dialect_t *d) {
  double best = 1e300, bytes = 0;
  for (size_t i = 0; i < n; i++)
    bytes += (double)len[i];
  for (int round = 0; round < 3; round++) {
    double t = sw_clock_s();
    for (size_t i = 0; i < n; i++) {
      sw_record_t *r = NULL;
      if (sw_record_parse_csv(ctx, data[i], len[i], "bench", d, NULL, 0, &r) != SW_OK) {
        fprintf(stderr, "bench_ingest: %s\n", ctx->msg);
        return 0;
      }
      sw_record_destroy(r);
    }
    double el = sw_clock_s() - t;
    if (el < best) best = el;
  }
  return bytes / 1e6 / best;
}

#ifdef SW_DIALECT_MAX_TIME_COLUMNS
/* Record r as a monitoring export would write it (see the top of the file). */
static char *export_text(const sw_record_t *r, size_t *len) {
  long long t0 = 0;
  sw_time_parse_utc(NULL, r->start_utc, &t0, NULL);
  t0 += 8 * 3600; /* local time at +08:00 */
  size_t cap = 256 + r->n_channels * 16 + r->n_samples * (40 + 14 * r->n_channels);
  char *b = malloc(cap);
  size_t n = (size_t)snprintf(b, cap, "Station Yang Zhuang\tExport 3.1\r\nDate\tTime\tBattery (V)");
  for (size_t c = 0; c < r->n_channels; c++)
    n += (size_t)snprintf(b + n, cap - n, "\tG%02zu (m/m)", c + 1);
  n += (size_t)snprintf(b + n, cap - n, "\r\n");
  for (size_t k = 0; k < r->n_samples; k++) {
    long long ms = (long long)((double)k * 1000.0 / r->rate_hz + 0.5);
    long long sod = (t0 + ms / 1000) % 86400; /* the date is written fixed: a bench needs no calendar */
    n += (size_t)snprintf(b + n, cap - n, "03-11-2026\t%02lld:%02lld:%02lld.%03lld\t12.5", sod / 3600,
                          sod / 60 % 60, sod % 60, ms % 1000);
    for (size_t c = 0; c < r->n_channels; c++)
      n += (size_t)snprintf(b + n, cap - n, "\t%.6e", r->ue[k * r->n_channels + c] * 1e-6);
    n += (size_t)snprintf(b + n, cap - n, "\r\n");
  }
  *len = n;
  return b;
}
#endif

/* The CSV reader alone, on the records of folder csv, and on a monitoring export. */
static void parse_only(sw_ctx_t *ctx, const char *csv, size_t n_pass) {
  char **data = calloc(n_pass, sizeof *data);
  size_t *len = calloc(n_pass, sizeof *len);
  for (size_t i = 0; i < n_pass; i++) {
    char path[512];
    snprintf(path, sizeof path, "%s/p%04zu.csv", csv, i);
    if (sw_file_read_all(ctx, path, SW_RECORD_MAX_BYTES, &data[i], &len[i]) != SW_OK) return;
  }
  sw_dialect_t d;
  sw_dialect_default(&d);
  printf("  CSV reader alone, one core: strainwatch-record 1: %.0f MB/s\n",
         parse_mbps(ctx, data, len, n_pass, &d));
#ifdef SW_DIALECT_MAX_TIME_COLUMNS
  size_t n_x = n_pass < 20 ? n_pass : 20;
  char **xd = calloc(n_x, sizeof *xd);
  size_t *xl = calloc(n_x, sizeof *xl);
  sw_column_map_t map[64];
  size_t n_map = 0;
  for (size_t i = 0; i < n_x; i++) {
    sw_record_t *r = NULL;
    if (sw_record_parse_csv(ctx, data[i], len[i], "bench", &d, NULL, 0, &r) != SW_OK) return;
    for (size_t c = 0; i == 0 && c < r->n_channels && c < 64; c++, n_map++) {
      snprintf(map[c].column, sizeof map[c].column, "G%02zu (m/m)", c + 1);
      snprintf(map[c].sensor, sizeof map[c].sensor, "%s", r->channel[c]);
      map[c].kind = SW_KIND_STRAIN;
      map[c].ignore = false;
    }
    xd[i] = export_text(r, &xl[i]);
    sw_record_destroy(r);
  }
  snprintf(map[n_map].column, sizeof map[n_map].column, "Battery (V)");
  map[n_map].ignore = true;
  n_map++;
  sw_dialect_t x;
  sw_dialect_default(&x);
  snprintf(x.name, sizeof x.name, "monitor");
  x.delimiter = '\t';
  x.header_lines = 1;
  x.comment_prefix[0] = '\0';
  x.unit_in_names = true;
  x.time_column[0] = '\0';
  snprintf(x.time_columns[0], SW_ID_MAX, "Date");
  snprintf(x.time_columns[1], SW_ID_MAX, "Time");
  x.n_time_columns = 2;
  snprintf(x.time_format, sizeof x.time_format, "%%d-%%m-%%Y %%H:%%M:%%S");
  x.time_zone_s = 8 * 3600;
  x.span = 2;
  snprintf(x.bridge, sizeof x.bridge, "yang-zhuang");
  x.columns = map;
  x.n_columns = n_map;
  printf(
      "  CSV reader alone, one core: monitoring export (tab, Date + Time stamps, m/m with exponents): %.0f "
      "MB/s (%zu files, %.1f MB each)\n",
      parse_mbps(ctx, xd, xl, n_x, &x), n_x, (double)xl[0] / 1e6);
  for (size_t i = 0; i < n_x; i++)
    free(xd[i]);
  free(xd);
  free(xl);
#endif
  for (size_t i = 0; i < n_pass; i++)
    free(data[i]);
  free(data);
  free(len);
}

int main(int argc, char **argv) {
  H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
  size_t n_pass = argc > 1 ? (size_t)atol(argv[1]) : 200;
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  ctx.verbosity = SW_QUIET;
  sw_config_t *cfg = NULL;
  sw_train_library_t *lib = NULL;
  sw_bridge_model_t *m = NULL;
  sw_profile_t *p = NULL;
  if (sw_config_load_preset(&ctx, "yang-zhuang", &cfg) || sw_train_library_load(&ctx, &lib) ||
      sw_bridge_model_create(&ctx, cfg, NULL, 0, &m) ||
      sw_profile_create(&ctx, SW_SPECTRUM_TBT3352, 2, 80, -1600, 1700, 0.1, 1, &p)) {
    fprintf(stderr, "bench_ingest: %s\n", ctx.msg);
    return 1;
  }
  char dir[] = "/tmp/strainwatch-bench-XXXXXX";
  if (!mkdtemp(dir)) return 1;
  char csv[256], h5[256];
  snprintf(csv, sizeof csv, "%s/csv", dir);
  snprintf(h5, sizeof h5, "%s/h5", dir);
  mkdir(csv, 0777);
  mkdir(h5, 0777);
  /* the period's records */
  sw_passage_plan_t *plan = calloc(n_pass, sizeof *plan);
  long long t0, t1;
  sw_period_unit_t unit;
  sw_period_parse(&ctx, "2026-11", &t0, &t1, &unit);
  sw_sim_plan_period(&ctx, cfg, t0, t1, n_pass, 1, NULL, plan);
  sw_sim_options_t o;
  sw_sim_options_default(cfg, &o);
  sw_sim_t *s = NULL;
  sw_sim_create(&ctx, m, &o, 64, &s);
  const sw_span_model_t *sp = &m->spans[1];
  sw_record_t *r = NULL;
  sw_record_create(&ctx, sp->n_sensors, (size_t)(o.window_s * o.rate_hz + 0.5), &r);
  size_t bytes_csv = 0, bytes_h5 = 0;
  for (size_t i = 0; i < n_pass; i++) {
    sw_train_model_t *t = NULL;
    sw_train_create(&ctx, cfg, lib, plan[i].train, plan[i].load, &t);
    const sw_sim_output_t *out;
    if (!t || sw_sim_run(s, t, plan[i].speed_mps, plan[i].direction, p, &out) != SW_OK) return 1;
    snprintf(r->bridge, sizeof r->bridge, "%s", m->name);
    r->span = 2;
    snprintf(r->passage, sizeof r->passage, "%s", plan[i].id);
    snprintf(r->start_utc, sizeof r->start_utc, "%s", plan[i].start_utc);
    r->rate_hz = o.rate_hz;
    snprintf(r->train, sizeof r->train, "%s", plan[i].train);
    r->speed_mps = plan[i].speed_mps;
    size_t sel[64];
    for (size_t j = 0; j < sp->n_sensors; j++) {
      sel[j] = sp->sensors[j]->index;
      snprintf(r->channel[j], sizeof r->channel[j], "%s", sp->sensors[j]->id);
    }
    sw_synth_options_t so = {0.5, 2.0, 5.0, plan[i].seed};
    sw_sim_synthesize(out, sel, sp->n_sensors, &so, r->ue);
    char path[512];
    struct stat sb;
    snprintf(path, sizeof path, "%s/p%04zu.csv", csv, i);
    sw_record_write_csv(&ctx, r, path);
    if (stat(path, &sb) == 0) bytes_csv += (size_t)sb.st_size;
    snprintf(path, sizeof path, "%s/p%04zu.h5", h5, i);
    const sw_record_t *one[1] = {r};
    sw_record_write_hdf5(&ctx, one, 1, path);
    if (stat(path, &sb) == 0) bytes_h5 += (size_t)sb.st_size;
    sw_train_destroy(t);
  }
  sw_record_destroy(r);
  sw_sim_destroy(s);
  long ncpu = sysconf(_SC_NPROCESSORS_ONLN);
  if (ncpu < 1) ncpu = 1;
  if (ncpu > 2) ncpu = 2;
  sw_feature_options_t fo;
  sw_feature_options_default(&fo);
  sw_extractor_t *x[2] = {NULL, NULL};
  double ts = sw_clock_s();
  for (int k = 0; k < 2; k++)
    sw_extractor_create(&ctx, m, lib, &fo, 20000, &x[k]);
  printf(
      "ingest benchmark: %zu passages, 32 sensors, 40 s at 400 Hz (preset, default noise); extractor set-up "
      "%.0f ms each\n",
      n_pass, 1e3 * (sw_clock_s() - ts) / 2);
  const char *kinds[2] = {"CSV", "HDF5"};
  const char *dirs[2] = {csv, h5};
  size_t bytes[2] = {bytes_csv, bytes_h5};
  for (int kind = 0; kind < 2; kind++) {
    for (long w = 1; w <= ncpu; w++) {
      char db[300];
      snprintf(db, sizeof db, "%s/archive-%d-%ld.db", dir, kind, w);
      sw_archive_t *a = NULL;
      if (sw_archive_open(&ctx, db, &a) != SW_OK) {
        fprintf(stderr, "%s\n", ctx.msg);
        return 1;
      }
      sw_ingest_stats_t st;
      const char *paths[1] = {dirs[kind]};
      double t = sw_clock_s();
      sw_ingest_paths(&ctx, a, x, (size_t)w, cfg, NULL, paths, 1, &st);
      double el = sw_clock_s() - t;
      printf("  %-4s on %ld core%s: %zu passages in %.2f s: %.1f MB/s, %.1f passages/s (%.1f ms each)\n",
             kinds[kind], w, w > 1 ? "s" : " ", st.ingested, el, (double)bytes[kind] / 1e6 / el,
             (double)st.ingested / el, 1e3 * el / (double)(st.ingested ? st.ingested : 1));
      sw_archive_close(a);
    }
  }
  /* the cost of the fatigue counting (issue 20): the same CSV ingest on one core with
   * the preset's fatigue details left out of the configuration */
  unsigned n_details = cfg->fatigue.details_count;
  cfg->fatigue.details_count = 0;
  sw_extractor_t *x0 = NULL;
  char db0[300];
  snprintf(db0, sizeof db0, "%s/archive-nofatigue.db", dir);
  sw_archive_t *a0 = NULL;
  if (sw_extractor_create(&ctx, m, lib, &fo, 20000, &x0) == SW_OK &&
      sw_archive_open(&ctx, db0, &a0) == SW_OK) {
    sw_ingest_stats_t st;
    const char *paths[1] = {csv};
    double t = sw_clock_s();
    sw_ingest_paths(&ctx, a0, &x0, 1, cfg, NULL, paths, 1, &st);
    double el = sw_clock_s() - t;
    printf("  CSV  on 1 core, without the %u fatigue details: %.1f MB/s, %.1f passages/s (%.1f ms each)\n",
           n_details, (double)bytes_csv / 1e6 / el, (double)st.ingested / el,
           1e3 * el / (double)(st.ingested ? st.ingested : 1));
  }
  sw_archive_close(a0);
  sw_extractor_destroy(x0);
  cfg->fatigue.details_count = n_details;
  parse_only(&ctx, csv, n_pass);
  char cmd[400];
  snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
  if (system(cmd) != 0) fprintf(stderr, "could not remove %s\n", dir);
  for (int k = 0; k < 2; k++)
    sw_extractor_destroy(x[k]);
  free(plan);
  sw_profile_destroy(p);
  sw_bridge_model_destroy(m);
  sw_train_library_destroy(lib);
  sw_config_destroy(cfg);
  return 0;
}
