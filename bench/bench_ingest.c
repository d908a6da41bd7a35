/* Ingest benchmark: a 200-passage period (preset, 32 sensors, 40 s at 400 Hz) is
 * simulated into a temporary folder as CSV records and as HDF5 files, then ingested
 * into a fresh archive with features, on one and on two workers. Prints MB/s and
 * passages/s; asserts nothing. Usage: bench_ingest [PASSAGES] */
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
