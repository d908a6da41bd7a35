/* Weighing benchmark (issue 21: at most 5 ms a passage on one core): the preset's
 * trains (CRH2, CRH380A, normal load) over span 2 at 60, 70, 81.6 and 90 m/s, default
 * noise and irregularity; each record's features extracted 9 times, and of each
 * extraction the time its weighing took (sw_extractor_weigh_seconds: the normal
 * equations, the girder's first mode, the solve) and its influence-line sums took
 * (sw_extractor_infl_seconds). Prints the medians; asserts
 * nothing. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sw_assess.h"
#include "sw_config.h"
#include "sw_model.h"
#include "sw_sim.h"

#include "bench_common.h"

#define BENCH_REPS 9

static int cmp_d(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

/* The record of one passage of t at v over span sp of model (cfg's window, noise,
 * drift and offsets) into *out (the caller's, sw_record_destroy). */
static sw_status_t passage_record(sw_ctx_t *ctx, const sw_config_t *cfg, const sw_bridge_model_t *model,
                                  const sw_span_model_t *sp, const sw_train_model_t *t, double v,
                                  sw_record_t **out) {
  sw_sim_options_t o;
  sw_sim_options_default(cfg, &o);
  sw_sim_t *s = NULL;
  const sw_sim_output_t *so_out = NULL;
  sw_status_t st = sw_sim_create(ctx, model, &o, t->n_axles, &s);
  if (st == SW_OK) st = sw_sim_run(s, t, v, 1, NULL, &so_out);
  if (st == SW_OK) st = sw_record_create(ctx, sp->n_sensors, so_out->n_samples, out);
  if (st == SW_OK) {
    sw_record_t *r = *out;
    snprintf(r->bridge, sizeof r->bridge, "%s", model->name);
    r->span = sp->number;
    snprintf(r->passage, sizeof r->passage, "bench");
    snprintf(r->start_utc, sizeof r->start_utc, "2026-11-03T08:00:00Z");
    r->rate_hz = so_out->rate_hz;
    size_t sel[64];
    for (size_t j = 0; j < sp->n_sensors && j < 64; j++) {
      sel[j] = sp->sensors[j]->index;
      snprintf(r->channel[j], sizeof r->channel[j], "%s", sp->sensors[j]->id);
    }
    sw_synth_options_t syn = {cfg->records.noise_ue, cfg->records.drift_ue, cfg->records.offset_ue, 1};
    sw_sim_synthesize(so_out, sel, sp->n_sensors, &syn, r->ue);
  }
  sw_sim_destroy(s);
  return st;
}

/* One train at one speed: the medians of the extraction's and its weighing's times. */
static int bench_one(sw_ctx_t *ctx, const sw_config_t *cfg, const sw_train_library_t *lib,
                     const sw_bridge_model_t *model, sw_extractor_t *ex, const char *train, double v) {
  sw_train_model_t *t = NULL;
  sw_record_t *r = NULL;
  if (sw_train_create(ctx, cfg, lib, train, SW_LOAD_NORMAL, &t) != SW_OK ||
      passage_record(ctx, cfg, model, &model->spans[1], t, v, &r) != SW_OK) {
    fprintf(stderr, "bench_weigh: %s\n", ctx->msg);
    sw_train_destroy(t);
    return 1;
  }
  double all[BENCH_REPS], weigh[BENCH_REPS], infl[BENCH_REPS], mass_t = NAN;
  char found[SW_ID_MAX] = "";
  for (int i = 0; i < BENCH_REPS; i++) {
    sw_passage_features_t *f = NULL;
    double w0 = sw_extractor_weigh_seconds(ex), i0 = sw_extractor_infl_seconds(ex), t0 = sw_clock_s();
    if (sw_extract_features(ctx, ex, r, SW_PERIOD_UNIT_MONTH, &f) != SW_OK) {
      fprintf(stderr, "bench_weigh: %s\n", ctx->msg);
      sw_record_destroy(r);
      sw_train_destroy(t);
      return 1;
    }
    all[i] = sw_clock_s() - t0;
    weigh[i] = sw_extractor_weigh_seconds(ex) - w0;
    infl[i] = sw_extractor_infl_seconds(ex) - i0;
    snprintf(found, sizeof found, "%s", f->train);
    mass_t = f->train_mass_kg / 1e3;
    sw_features_destroy(f);
  }
  qsort(all, BENCH_REPS, sizeof all[0], cmp_d);
  qsort(weigh, BENCH_REPS, sizeof weigh[0], cmp_d);
  qsort(infl, BENCH_REPS, sizeof infl[0], cmp_d);
  printf("%-8s %5.1f m/s  %-8s %3zu axles  %6.1f t   weighing %6.2f ms   influence sums %5.2f ms   features "
         "%6.2f ms\n",
         train, v, found, t->n_axles, mass_t, 1e3 * weigh[BENCH_REPS / 2], 1e3 * infl[BENCH_REPS / 2],
         1e3 * all[BENCH_REPS / 2]);
  sw_record_destroy(r);
  sw_train_destroy(t);
  return 0;
}

int main(void) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_config_t *cfg = NULL;
  bench_extractor_t b = {NULL, NULL, NULL};
  int rc = 1;
  if (sw_config_load_preset(&ctx, "yang-zhuang", &cfg) == SW_OK &&
      bench_extractor_open(&ctx, cfg, 40000, &b) == SW_OK) {
    const sw_train_library_t *lib = b.lib;
    const sw_bridge_model_t *model = b.model;
    sw_extractor_t *ex = b.ex;
    printf("median of %d extractions of one passage over span 2, one core (goal: weighing <= 5 ms)\n",
           BENCH_REPS);
    const char *trains[] = {"CRH2", "CRH380A"};
    const double speeds[] = {60, 70, 81.6, 90};
    rc = 0;
    for (size_t i = 0; i < 2 && !rc; i++)
      for (size_t j = 0; j < 4 && !rc; j++)
        rc = bench_one(&ctx, cfg, lib, model, ex, trains[i], speeds[j]);
  } else {
    fprintf(stderr, "bench_weigh: %s\n", ctx.msg);
  }
  bench_extractor_close(&b);
  sw_config_destroy(cfg);
  return rc;
}
