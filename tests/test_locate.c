/* Degradation location on simulated periods (default noise, irregularity, the
 * configured mix of trains, speeds, loads and directions): a healthy period against
 * another finds nothing; a degraded one is found within one sensor spacing, and
 * nowhere else (paper §3.2, working conditions I, V, IX). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "sw_assess.h"
#include "sw_sim.h"

#define N_PASSAGES 24

/* Reduced mode (check.h): periods of N_REDUCED passages with 24 s records (the train
 * has left span 2 after about 8 s; location uses the forced response), and the
 * healthy case and condition IX (two zones) only. Fewer passages widen the
 * standard errors of the medians, so z falls by about √(24/N_REDUCED); the checks
 * are the same. */
#define N_REDUCED 6
static size_t n_passages = N_PASSAGES;

static sw_ctx_t ctx;
static sw_config_t *cfg;
static sw_train_library_t *lib;
static sw_bridge_model_t *healthy;
static sw_extractor_t *ex;
static sw_profile_t *prof;
static int setup_failed; /* a set-up step of period() failed: the program stops */

/* A period simulated on the bridge model m (healthy or degraded), its passages'
 * features extracted with the healthy model as ingest would. */
static size_t period(const sw_bridge_model_t *m, unsigned long long seed, sw_passage_features_t **f) {
  sw_passage_plan_t plan[N_PASSAGES];
  long long t0, t1;
  sw_period_unit_t u;
  sw_sim_options_t o;
  sw_sim_options_default(cfg, &o);
  if (check_reduced()) o.window_s = 24.0;
  sw_sim_t *s = NULL;
  const sw_span_model_t *sp = &m->spans[1];
  sw_record_t *r = NULL;
  size_t k = 0;
  if (!CHECK_SETUP(sw_period_parse(&ctx, "2026-11", &t0, &t1, &u), ctx.msg) ||
      !CHECK_SETUP(sw_sim_plan_period(&ctx, cfg, t0, t1, n_passages, seed, NULL, plan), ctx.msg) ||
      !CHECK_SETUP(sw_sim_create(&ctx, m, &o, 64, &s), ctx.msg) ||
      !CHECK_SETUP(sw_record_create(&ctx, sp->n_sensors, (size_t)(o.window_s * o.rate_hz + 0.5), &r),
                   ctx.msg)) {
    setup_failed = 1;
  }
  for (size_t i = 0; !setup_failed && i < n_passages; i++) {
    sw_train_model_t *t = NULL;
    const sw_sim_output_t *out = NULL;
    if (sw_train_create(&ctx, cfg, lib, plan[i].train, plan[i].load, &t) != SW_OK ||
        sw_sim_run(s, t, plan[i].speed_mps, plan[i].direction, prof, &out) != SW_OK) {
      sw_train_destroy(t);
      continue;
    }
    snprintf(r->bridge, sizeof r->bridge, "%s", m->name);
    r->span = 2;
    memcpy(r->passage, plan[i].id, sizeof plan[i].id); /* 48 bytes, terminated */
    snprintf(r->start_utc, sizeof r->start_utc, "%s", plan[i].start_utc);
    r->rate_hz = o.rate_hz;
    size_t sel[64];
    for (size_t j = 0; j < sp->n_sensors; j++) {
      sel[j] = sp->sensors[j]->index;
      snprintf(r->channel[j], sizeof r->channel[j], "%s", sp->sensors[j]->id);
    }
    sw_synth_options_t so = {cfg->records.noise_ue, cfg->records.drift_ue, cfg->records.offset_ue,
                             plan[i].seed};
    sw_sim_synthesize(out, sel, sp->n_sensors, &so, r->ue);
    if (sw_extract_features(&ctx, ex, r, SW_PERIOD_UNIT_MONTH, &f[k]) == SW_OK) k++;
    sw_train_destroy(t);
  }
  sw_record_destroy(r);
  sw_sim_destroy(s);
  return k;
}

/* Runs a case: every flagged sensor within 1.0 m of a zone centre, every zone found. */
static void run_case(const char *what, const sw_cfg_damage_t *dz, size_t nz, sw_passage_features_t **base,
                     size_t nb, unsigned long long seed) {
  sw_bridge_model_t *m = healthy;
  if (nz && sw_bridge_model_create(&ctx, cfg, dz, nz, &m) != SW_OK) {
    CHECK(0);
    return;
  }
  sw_passage_features_t *cur[N_PASSAGES];
  size_t nc = period(m, seed, cur);
  if (setup_failed) {
    if (m != healthy) sw_bridge_model_destroy(m);
    return;
  }
  CHECK(nc >= n_passages - 2);
  sw_locate_options_t o;
  sw_locate_options_default(&o);
  sw_location_t *loc = calloc(1, sizeof *loc);
  CHECK(sw_locate_damage(&ctx, (const sw_passage_features_t *const *)base, nb,
                         (const sw_passage_features_t *const *)cur, nc, &o, loc) == SW_OK);
  const sw_span_model_t *sp = &healthy->spans[1];
  printf("%s: %zu flagged:", what, loc->n_flagged);
  double zmax_other = 0;
  for (size_t j = 0; j < loc->n_sensors; j++) {
    double x = sp->sensors[j]->x_fixed_m;
    int near = 0;
    for (size_t q = 0; q < nz; q++)
      near |= fabs(x - dz[q].x_m) <= 1.0;
    if (loc->sensor[j].flagged)
      printf(" %s (x %.1f, %+.1f %%, z %.1f)", loc->sensor[j].id, x, 100 * loc->sensor[j].change,
             loc->sensor[j].z);
    if (loc->sensor[j].flagged) CHECK(near);
    if (!near && isfinite(loc->sensor[j].z)) zmax_other = fmax(zmax_other, loc->sensor[j].z);
  }
  printf("; largest z elsewhere %.1f\n", zmax_other);
  for (size_t q = 0; q < nz; q++) {
    int found = 0;
    for (size_t j = 0; j < loc->n_sensors; j++)
      found |= loc->sensor[j].flagged && fabs(sp->sensors[j]->x_fixed_m - dz[q].x_m) <= 1.0;
    CHECK(found);
  }
  if (nz == 0) CHECK(loc->n_flagged == 0);
  free(loc);
  for (size_t i = 0; i < nc; i++)
    sw_features_destroy(cur[i]);
  if (m != healthy) sw_bridge_model_destroy(m);
}

int main(void) {
  sw_ctx_init(&ctx);
  sw_feature_options_t fo;
  sw_feature_options_default(&fo);
  sw_passage_features_t *base[N_PASSAGES];
  size_t nb = 0;
  if (!CHECK_SETUP(sw_config_load_preset(&ctx, "yang-zhuang", &cfg), ctx.msg) ||
      !CHECK_SETUP(sw_train_library_load(&ctx, &lib), ctx.msg) ||
      !CHECK_SETUP(sw_bridge_model_create(&ctx, cfg, NULL, 0, &healthy), ctx.msg) ||
      !CHECK_SETUP(sw_profile_create(&ctx, SW_SPECTRUM_TBT3352, 2, 80, -1600, 1700, 0.1, 9, &prof),
                   ctx.msg) ||
      !CHECK_SETUP(sw_extractor_create(&ctx, healthy, lib, &fo, 20000, &ex), ctx.msg))
    goto done;
  if (check_reduced()) n_passages = N_REDUCED;
  nb = period(healthy, 1001, base);
  if (setup_failed) goto done;
  CHECK(nb >= n_passages - 2);
  run_case("healthy against healthy", NULL, 0, base, nb, 2002);
  const sw_cfg_damage_t mid = {2, 15.75, 1.0, 0.3};
  if (!check_reduced()) run_case("30 % at mid-span (condition I)", &mid, 1, base, nb, 3003);
  const sw_cfg_damage_t b43 = {2, 4.3, 1.0, 0.2};
  if (!check_reduced()) run_case("20 % at 4.3 m (condition V)", &b43, 1, base, nb, 4004);
  const sw_cfg_damage_t two[2] = {{2, 4.3, 1.0, 0.3}, {2, 22.3, 1.0, 0.3}};
  run_case("30 % at 4.3 and 22.3 m (condition IX)", two, 2, base, nb, 5005);
  if (setup_failed) goto done;
  /* too few passages */
  sw_location_t *loc = calloc(1, sizeof *loc);
  sw_locate_options_t o;
  sw_locate_options_default(&o);
  CHECK(sw_locate_damage(&ctx, (const sw_passage_features_t *const *)base, 2,
                         (const sw_passage_features_t *const *)base, 1, &o, loc) == SW_EDATA);
  free(loc);
done:
  for (size_t i = 0; i < nb; i++)
    sw_features_destroy(base[i]);
  sw_extractor_destroy(ex);
  sw_profile_destroy(prof);
  sw_bridge_model_destroy(healthy);
  sw_train_library_destroy(lib);
  sw_config_destroy(cfg);
  return check_summary();
}
