/* Timings of the calibration on the built-in bridge: one model build (mesh,
 * assembly, LAPACK modes, sensor operators) and the degradation calibration of
 * span 2 (10 degrees at each of 32 sensors: 320 degraded models) on 1 and 2
 * threads; and the passage features of a known train (CRH2, by its signature) and
 * of a train in no library (a Co'Co' locomotive and 14 wagons, measured) of about
 * the same length (201 m, 216 m) on span 2 of the preset at 40 m/s, and on the short
 * span of the tests of measured trains at 20 and 40 m/s (with a railcar in no library
 * too). Prints figures only; `bench_assess features` times the passage features
 * alone. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "sw_assess.h"
#include "sw_config.h"
#include "sw_model.h"
#include "sw_sim.h"

#include "../tests/unknown_trains.h"
#include "bench_common.h"

static int cmp_d(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

/* The median time (s) of sw_extract_features on the passage of train (from cfg and
 * lib) at v over span `span` (1-based) of model, a bridge of bridge_m (m; the record
 * long enough for the train to cross it), default noise; 0 on failure. *cpu the
 * median of the thread's CPU time, *found the train named, *method how. A record a
 * sample longer or shorter moves the known train's time by some 5 % (the signature
 * fit's iterations), so the preset's length is as it always was. */
static double features_time(sw_ctx_t *ctx, const sw_config_t *cfg, const sw_train_library_t *lib,
                            const sw_bridge_model_t *model, size_t span, double bridge_m, sw_extractor_t *ex,
                            const char *train, double v, double *cpu, char *found, char *method) {
  sw_train_model_t *t = NULL;
  if (sw_train_create(ctx, cfg, lib, train, SW_LOAD_NORMAL, &t) != SW_OK) return 0;
  sw_sim_options_t o;
  sw_sim_options_default(cfg, &o);
  o.trigger_distance_m = 200;
  o.window_s = (200 + bridge_m + t->length_m) / v + 8;
  sw_sim_t *s = NULL;
  const sw_sim_output_t *out = NULL;
  sw_record_t *r = NULL;
  double med = 0;
  const sw_span_model_t *sp = &model->spans[span - 1];
  if (sw_sim_create(ctx, model, &o, t->n_axles, &s) == SW_OK && sw_sim_run(s, t, v, 1, NULL, &out) == SW_OK &&
      sw_record_create(ctx, sp->n_sensors, out->n_samples, &r) == SW_OK) {
    snprintf(r->bridge, sizeof r->bridge, "%s", model->name);
    r->span = (unsigned)span;
    snprintf(r->passage, sizeof r->passage, "bench");
    snprintf(r->start_utc, sizeof r->start_utc, "2026-11-03T08:00:00Z");
    r->rate_hz = out->rate_hz;
    size_t sel[64];
    for (size_t j = 0; j < sp->n_sensors; j++) {
      sel[j] = sp->sensors[j]->index;
      snprintf(r->channel[j], sizeof r->channel[j], "%s", sp->sensors[j]->id);
    }
    sw_synth_options_t so = {cfg->records.noise_ue, cfg->records.drift_ue, cfg->records.offset_ue, 1};
    sw_sim_synthesize(out, sel, sp->n_sensors, &so, r->ue);
    double dt[9], dc[9];
    for (int i = 0; i < 9; i++) {
      sw_passage_features_t *f = NULL;
      double t0 = sw_clock_s(), c0 = bench_cpu_s();
      if (sw_extract_features(ctx, ex, r, SW_PERIOD_UNIT_MONTH, &f) != SW_OK) break;
      dt[i] = sw_clock_s() - t0;
      dc[i] = bench_cpu_s() - c0;
      snprintf(found, SW_ID_MAX, "%s", f->train);
      snprintf(method, 64, "%s", f->method);
      sw_features_destroy(f);
      if (i == 8) {
        qsort(dt, 9, sizeof dt[0], cmp_d);
        qsort(dc, 9, sizeof dc[0], cmp_d);
        med = dt[4];
        *cpu = dc[4];
      }
    }
  }
  sw_record_destroy(r);
  sw_sim_destroy(s);
  sw_train_destroy(t);
  return med;
}

/* Known and unknown trains' features; returns non-zero on failure. */
static int bench_unknown(sw_ctx_t *ctx, const sw_config_t *cfg) {
  /* the preset with a freight train of its own, for simulating only: the extractor
   * is built from the preset, which does not know it */
  char *yaml = malloc(1 << 16);
  if (!yaml) return 1;
  FILE *mf = fmemopen(yaml, 1 << 16, "w");
  if (!mf) return 1;
  sw_config_write(cfg, mf);
  fprintf(mf, "trains:\n  - name: FRT\n    cars:\n"
              "      - {length_m: 20.0, axles_m: [2.6, 4.45, 6.3, 13.7, 15.55, 17.4], axle_loads_N: "
              "[220650, 220650, 220650, 220650, 220650, 220650]}\n");
  for (int w = 0; w < 14; w++)
    fprintf(mf, "      - {length_m: 14.0, axles_m: [1.9, 3.7, 10.3, 12.1], axle_loads_N: [%d, %d, %d, %d]}\n",
            200000 + 1000 * (w % 5), 200000 + 1000 * (w % 5), 210000, 210000);
  fclose(mf);
  sw_config_t *cfg_sim = NULL;
  bench_extractor_t b = {NULL, NULL, NULL};
  int rc = 1;
  if (sw_config_load_string(ctx, yaml, strlen(yaml), "bench", &cfg_sim) == SW_OK &&
      bench_extractor_open(ctx, cfg, 20000, &b) == SW_OK) {
    const sw_train_library_t *lib = b.lib;
    const sw_bridge_model_t *model = b.model;
    sw_extractor_t *ex = b.ex;
    char k_train[SW_ID_MAX] = "", k_method[64] = "", u_train[SW_ID_MAX] = "", u_method[64] = "";
    double ck = 0, cu = 0;
    double tk = features_time(ctx, cfg_sim, lib, model, 2, 3 * 32.7, ex, "CRH2", 40, &ck, k_train, k_method);
    double tu = features_time(ctx, cfg_sim, lib, model, 2, 3 * 32.7, ex, "FRT", 40, &cu, u_train, u_method);
    if (tk > 0 && tu > 0) {
      printf("features, known train (CRH2, 201 m, 40 m/s: %s by %s): %8.2f ms (CPU %.2f ms)\n", k_train,
             k_method, 1e3 * tk, 1e3 * ck);
      printf("features, unknown train (216 m, 40 m/s: %s, %s): %8.2f ms (CPU %.2f ms)\n", u_train, u_method,
             1e3 * tu, 1e3 * cu);
      printf("unknown / known: %.2f, by CPU time %.2f (goal <= 2)\n", tu / tk, cu / ck);
      rc = 0;
    }
  }
  if (rc) fprintf(stderr, "bench_assess: %s\n", ctx->msg);
  bench_extractor_close(&b);
  sw_config_destroy(cfg_sim);
  free(yaml);
  return rc;
}

/* Known and unknown trains' features on the short span of the tests of measured
 * trains (ten gauges over 16 m: the gauge-pair lags are few, so the deconvolution
 * searches the speed of every measured train); returns non-zero on failure. */
static int bench_unknown_short(sw_ctx_t *ctx) {
  static char yaml[16384] = UNKNOWN_SHORT_SPAN_YAML "trains:\n";
  train_yaml(unknown_freight_long(), yaml, sizeof yaml);
  train_yaml(unknown_dmu2(), yaml, sizeof yaml);
  sw_config_t *cfg = NULL, *cfg_sim = NULL;
  bench_extractor_t b = {NULL, NULL, NULL};
  int rc = 1;
  if (sw_config_load_string(ctx, yaml, strlen(yaml), "bench-short-sim", &cfg_sim) == SW_OK &&
      sw_config_load_string(ctx, UNKNOWN_SHORT_SPAN_YAML, strlen(UNKNOWN_SHORT_SPAN_YAML), "bench-short",
                            &cfg) == SW_OK &&
      bench_extractor_open(ctx, cfg, 20000, &b) == SW_OK) {
    const sw_train_library_t *lib = b.lib;
    const sw_bridge_model_t *model = b.model;
    sw_extractor_t *ex = b.ex;
    rc = 0;
    static const double speeds[] = {20, 40};
    for (size_t k = 0; k < 2 && !rc; k++) {
      char k_train[SW_ID_MAX] = "", k_method[64] = "", u_train[SW_ID_MAX] = "", u_method[64] = "";
      char d_train[SW_ID_MAX] = "", d_method[64] = "";
      double ck = 0, cu = 0, cd = 0, v = speeds[k];
      double tk = features_time(ctx, cfg_sim, lib, model, 1, 16.7, ex, "CRH2", v, &ck, k_train, k_method);
      double tu = features_time(ctx, cfg_sim, lib, model, 1, 16.7, ex, "FRT", v, &cu, u_train, u_method);
      double td = features_time(ctx, cfg_sim, lib, model, 1, 16.7, ex, "DMU2", v, &cd, d_train, d_method);
      if (!(tk > 0 && tu > 0 && td > 0)) {
        rc = 1;
        break;
      }
      printf("short span (16 m, 10 gauges) at %.0f m/s: known CRH2 (201 m: %s by %s) CPU %.2f ms; unknown "
             "FRT (216 m: %s, %s) CPU %.2f ms, %.2f times; unknown DMU2 (48 m: %s, %s) CPU %.2f ms, %.2f "
             "times\n",
             v, k_train, k_method, 1e3 * ck, u_train, u_method, 1e3 * cu, cu / ck, d_train, d_method,
             1e3 * cd, cd / ck);
    }
  }
  if (rc) fprintf(stderr, "bench_assess: %s\n", ctx->msg);
  bench_extractor_close(&b);
  sw_config_destroy(cfg);
  sw_config_destroy(cfg_sim);
  return rc;
}

int main(int argc, char **argv) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_config_t *cfg = NULL;
  if (sw_config_load_preset(&ctx, "yang-zhuang", &cfg) != SW_OK) return 1;
  if (bench_unknown(&ctx, cfg) || bench_unknown_short(&ctx)) return 1;
  if (argc > 1 && strcmp(argv[1], "features") == 0) { /* the passage features only */
    sw_config_destroy(cfg);
    return 0;
  }
  const int reps = 20;
  double t0 = sw_clock_s();
  for (int r = 0; r < reps; r++) {
    sw_bridge_model_t *m = NULL;
    if (sw_bridge_model_create(&ctx, cfg, NULL, 0, &m) != SW_OK) return 1;
    sw_bridge_model_destroy(m);
  }
  printf("model build (3 spans, modes, sensor operators):      %8.2f ms\n", 1e3 * (sw_clock_s() - t0) / reps);
  for (size_t threads = 1; threads <= 2; threads++) {
    sw_span_calibration_t cal;
    t0 = sw_clock_s();
    if (sw_calibrate_degrees(&ctx, cfg, 2, &cfg->assessment.calibration, threads, NULL, NULL, &cal) != SW_OK)
      return 1;
    double dt = sw_clock_s() - t0;
    printf("degradation calibration, span 2, %zu curves x %zu degrees, %zu thread%s: %6.2f s\n", cal.n_curves,
           cal.n_curves ? cal.curve[0].n : 0, threads, threads > 1 ? "s" : " ", dt);
    sw_span_calibration_free(&cal);
  }
  sw_config_destroy(cfg);
  return 0;
}
