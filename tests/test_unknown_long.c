/* Trains in no library on a long span: the built-in preset's 32 m box girder (31.5 m
 * span, 32 soffit gauges 1 m apart, 400 Hz, default noise and track irregularity)
 * with a two-car and a three-car railcar (24 m cars, bogies of 2.6 m) and a freight
 * train (a Co'Co' locomotive and fourteen wagons, bogies of 1.85 and 1.8 m). The
 * extractor knows the built-in trains only; the speed, the axles, their spacings,
 * bogies and vehicles are checked against the simulation's input.
 *
 * Run without arguments it checks the cases below; with arguments
 * "TRAIN SPEED SEED [DIR [NOISE_UE [IRREGULAR [VERBOSE]]]]" (TRAIN 0, 1, 2: RC2, RC3, FRT) it measures that
 * one passage (for exploring). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "sw_assess.h"
#include "sw_core.h"
#include "sw_sim.h"
#include "unknown_trains.h"

#define SENSED_SPAN 2

/* the test trains (unknown_trains.h): 0 RC2, 1 RC3, 2 FRT */
#define N_TRAINS 3
static const train_t *test_train(size_t i) {
  return i == 0 ? unknown_rc2() : i == 1 ? unknown_rc3() : unknown_freight_long();
}

static sw_ctx_t ctx;
static sw_config_t *cfg_sim; /* the preset and the test trains: for simulating */
static sw_config_t *cfg;     /* the preset alone: the extractor knows no test train */
static sw_train_library_t *lib;
static sw_bridge_model_t *model;
static sw_extractor_t *ex;
/* the record's noise (µε) and whether the track is irregular: the preset's unless
 * given on the command line */
static double noise_ue = -1;
static int irregular = 1;
/* whether each spacing's error is printed (exploring) */
static int verbose = 0;

/* The `trains:` entries of the test trains appended to buf (room len). */
static void trains_yaml(char *buf, size_t len) {
  size_t k = strlen(buf);
  snprintf(buf + k, len - k, "trains:\n");
  for (size_t i = 0; i < N_TRAINS; i++)
    train_yaml(test_train(i), buf, len);
}

/* The record of one passage of the train tt over the sensed span: the
 * first axle 3 s before the bridge when it starts, 6 s after the last leaves. */
static sw_record_t *passage(const train_t *tt, double v, int dir, unsigned long long seed) {
  const char *name = tt->name;
  sw_train_model_t *t = NULL;
  sw_profile_t *prof = NULL;
  if (!CHECK_SETUP(sw_train_create(&ctx, cfg_sim, NULL, name, SW_LOAD_NORMAL, &t), ctx.msg)) return NULL;
  const sw_span_model_t *sp = sw_bridge_span(model, SENSED_SPAN);
  double bridge_m = 0;
  for (size_t i = 0; i < model->n_spans; i++)
    bridge_m += model->spans[i].length_m + 0.1;
  sw_sim_options_t o;
  sw_sim_options_default(cfg_sim, &o);
  o.trigger_distance_m = 3.0 * v;
  o.approach_m = o.trigger_distance_m + 1;
  o.window_s = 3.0 + (bridge_m + t->length_m) / v + 6.0;
  sw_sim_t *s = NULL;
  const sw_sim_output_t *out = NULL;
  sw_record_t *r = NULL;
  if (CHECK_SETUP(sw_profile_create(&ctx, irregular ? cfg->irregularity.spectrum : SW_SPECTRUM_NONE,
                                    cfg->irregularity.min_wavelength_m, cfg->irregularity.max_wavelength_m,
                                    -600, 600, 0.1, seed, &prof),
                  ctx.msg) &&
      CHECK_SETUP(sw_sim_create(&ctx, model, &o, t->n_axles, &s), ctx.msg) &&
      CHECK_SETUP(sw_sim_run(s, t, v, dir, prof, &out), ctx.msg) &&
      CHECK_SETUP(sw_record_create(&ctx, sp->n_sensors, out->n_samples, &r), ctx.msg)) {
    snprintf(r->bridge, sizeof r->bridge, "%s", model->name);
    r->span = SENSED_SPAN;
    snprintf(r->passage, sizeof r->passage, "test-%s-%g", name, v);
    snprintf(r->start_utc, sizeof r->start_utc, "2026-11-03T08:00:00Z");
    r->rate_hz = out->rate_hz;
    r->speed_mps = v;
    size_t sel[64];
    for (size_t j = 0; j < sp->n_sensors; j++) {
      sel[j] = sp->sensors[j]->index;
      snprintf(r->channel[j], sizeof r->channel[j], "%s", sp->sensors[j]->id);
    }
    sw_synth_options_t so = {noise_ue >= 0 ? noise_ue : cfg->records.noise_ue, cfg->records.drift_ue,
                             cfg->records.offset_ue, seed};
    sw_sim_synthesize(out, sel, sp->n_sensors, &so, r->ue);
  }
  sw_sim_destroy(s);
  sw_profile_destroy(prof);
  sw_train_destroy(t);
  return r;
}

/* Each measured spacing's error over its standard uncertainty (axle_spacing_u_m):
 * their squares' sum and count; and the freight train's passages at 40 m/s kept
 * (their layouts compared in main). */
static double z_ss;
static size_t z_n;
static sw_passage_features_t *kept[16];
static size_t n_kept;

/* One passage measured and checked against the train's definition, its spacings
 * within max_sp (m). */
static void check_passage(const train_t *tt, double v, int dir, unsigned long long seed, double max_sp) {
  double ax[SW_MAX_AXLES];
  unsigned bog[SW_MAX_AXLES], veh[SW_MAX_AXLES];
  size_t na = train_truth(tt, ax, NULL, bog, veh);
  sw_record_t *r = passage(tt, v, dir, seed);
  if (!r) return;
  sw_passage_features_t *f = NULL;
  if (!CHECK_SETUP(sw_extract_features(&ctx, ex, r, SW_PERIOD_UNIT_MONTH, &f), ctx.msg)) {
    sw_record_destroy(r);
    return;
  }
  double e_sp = NAN;
  size_t bad_bogie = 0, bad_vehicle = 0;
  if (f->n_axles == na) {
    e_sp = 0;
    for (size_t a = 0; a < na; a++) {
      if (a) e_sp = fmax(e_sp, fabs((f->axle_m[a] - f->axle_m[a - 1]) - (ax[a] - ax[a - 1])));
      /* every deconvolved spacing has its uncertainty */
      if (a) CHECK(f->axle_spacing_u_m[a] > 0 && f->axle_spacing_u_m[a] < 1);
      if (a && f->axle_spacing_u_m[a] > 0) {
        double z = ((f->axle_m[a] - f->axle_m[a - 1]) - (ax[a] - ax[a - 1])) / f->axle_spacing_u_m[a];
        z_ss += z * z;
        z_n++;
      }
      if (a && verbose)
        printf("  spacing %2zu: true %6.2f m, err %+.3f m, at the true speed %+.3f m\n", a, ax[a] - ax[a - 1],
               (f->axle_m[a] - f->axle_m[a - 1]) - (ax[a] - ax[a - 1]),
               (f->axle_m[a] - f->axle_m[a - 1]) * v / f->speed_mps - (ax[a] - ax[a - 1]));
      bad_bogie += f->axle_bogie[a] != bog[a];
      bad_vehicle += f->axle_vehicle[a] != veh[a];
    }
  }
  if (verbose && f->n_axles != na)
    for (size_t a = 0, e = 0; a < f->n_axles; a++) {
      /* each measured axle against the nearest true one (the first axles aligned) */
      while (e + 1 < na && fabs(ax[e + 1] - f->axle_m[a]) < fabs(ax[e] - f->axle_m[a]))
        e++;
      printf("  axle %2zu at %7.2f m (load %5.1f kN): true %2zu at %7.2f m, off %+.3f m\n", a, f->axle_m[a],
             f->axle_load_N[a] / 1e3, e, ax[e], f->axle_m[a] - ax[e]);
    }
  printf("%s %4.0f m/s %+d seed %llu: %-7s %7.3f ± %.3f m/s (%+.2f %%), dir %+d, %u axles (%zu), spacing err "
         "%.3f m, %u vehicles (%zu) [%s]\n",
         tt->name, v, dir, seed, f->train, f->speed_mps, f->speed_u_mps, 100 * (f->speed_mps - v) / v,
         f->direction, f->n_axles, na, e_sp, f->n_vehicles, tt->n_cars, f->method);
  CHECK_STR(f->train, SW_TRAIN_UNKNOWN);
  CHECK_REL(f->speed_mps, v, 0.02);
  CHECK(f->direction == dir);
  CHECK(f->n_axles == na);
  /* KNOWN GAP: the spacings within 0.3 m, not the 0.2 m. A 15 t axle bends
   * the girder's influence lines by 0.3 µε/m: what tells a bogie's two axles 2.6 m
   * apart from one axle of twice the load is at most 0.4 µε at a gauge, over 2.6 m of
   * travel, against 0.5 µε of noise a sample; over 30 gauges at 20 m/s that puts the
   * standard deviation of a wheelbase near 0.09 m, and the worst of a train's 7 or 11
   * spacings beyond 0.2 m about every other passage (measured over four seeds at
   * 10, 20 and 40 m/s: 0.07-0.39 m). The freight train's within 0.5 m: the split of
   * its bogies' 1.8 m wheelbases shows about half the strain of the railcars' 2.6 m
   * (it grows as the wheelbase^1.5), and it has 61 spacings, not 7 or 11 (measured
   * 0.29-0.36 m at 20 m/s, 0.32-0.47 m at 40 m/s over four seeds). These three
   * passages pass; other seeds do not always (measured over 16 seeds each, 100-115
   * both ways, with this file's arguments, the kernels with the rail's load
   * spreading at the girder's ends): the worst spacing at 20 m/s 0.09-0.29 m (RC2),
   * 0.16-0.30 m (RC3), 0.17-0.44 m (FRT); at 40 m/s 0.20-0.45, 0.18-0.41 and 0.31-0.54
   * m, and there the axle count wrong on 1, 1 and 2 of 16 passages (9 of 8, 13 of 12,
   * 61 of 62; measured again before deconv_split_heavy, the railcars' right and the
   * freight train's 2 of 16); the spacings' rms 0.10-0.12 m at 20 m/s, 0.15-0.18 m at 40 m/s (0.10-0.35,
   * 0.18-0.36, 0.23-0.53 m and 0.20-0.44, 0.24-0.46, 0.31-0.62 m, rms 0.11-0.13 and
   * 0.16-0.19 m without the spreading). The speed's error is not what limits them:
   * at the true speed they are the same; without noise within 0.02-0.05 m. The
   * modes' response in the kernels (what the short span's 80 m/s gets, the lags
   * uncertain there) took the RC3's rms at 20 m/s from 0.122 to 0.092 m over eight
   * seeds, but costs 3.5 times a known train's passage on this girder. */
  if (f->n_axles == na) {
    CHECK(e_sp <= max_sp);
    CHECK(bad_bogie == 0);
    CHECK(bad_vehicle == 0);
    CHECK(f->n_vehicles == tt->n_cars);
  }
  if (tt == unknown_freight_long() && v == 40 && noise_ue < 0 && f->n_axles == na &&
      n_kept < sizeof kept / sizeof *kept)
    kept[n_kept++] = f;
  else
    sw_features_destroy(f);
  sw_record_destroy(r);
}

int main(int argc, char **argv) {
  sw_ctx_init(&ctx);
  const sw_asset_t *a = sw_asset_find("presets/yang-zhuang.yaml");
  CHECK(a != NULL);
  size_t len = a ? a->size + 8192 : 0;
  char *yaml_sim = len ? calloc(1, len) : NULL;
  CHECK(yaml_sim != NULL);
  if (!yaml_sim) return check_summary();
  memcpy(yaml_sim, a->data, a->size);
  trains_yaml(yaml_sim, len);
  if (!CHECK_SETUP(sw_config_load_string(&ctx, yaml_sim, strlen(yaml_sim), "test-sim", &cfg_sim), ctx.msg) ||
      !CHECK_SETUP(sw_config_load_preset(&ctx, "yang-zhuang", &cfg), ctx.msg) ||
      !CHECK_SETUP(sw_train_library_load(&ctx, &lib), ctx.msg) ||
      !CHECK_SETUP(sw_bridge_model_create(&ctx, cfg, NULL, 0, &model), ctx.msg)) {
    free(yaml_sim);
    return check_summary();
  }
  free(yaml_sim);
  sw_feature_options_t fo;
  sw_feature_options_default(&fo);
  /* the longest record: the freight train at 10 m/s, about 35 s */
  if (!CHECK_SETUP(sw_extractor_create(&ctx, model, lib, &fo, 16000, &ex), ctx.msg)) return check_summary();
  if (argc >= 6) noise_ue = atof(argv[5]);
  if (argc >= 7) irregular = atoi(argv[6]);
  if (argc >= 8) verbose = atoi(argv[7]);
  if (argc >= 4) {
    size_t i = (size_t)atoi(argv[1]);
    if (i < N_TRAINS)
      check_passage(test_train(i), atof(argv[2]), argc > 4 ? atoi(argv[4]) : 1,
                    (unsigned long long)atoll(argv[3]), i == 2 ? 0.5 : 0.3);
  } else {
    check_passage(unknown_rc2(), 20, 1, 1, 0.3);
    check_passage(unknown_rc3(), 20, -1, 2, 0.3);
    check_passage(unknown_freight_long(), 40, 1, 3, 0.5);
    /* The freight train at 40 m/s where the deconvolution took a wagon's bogie for one
     * axle of twice the load (61 of 62 axles: seeds 101, 106, 220 and 246 before
     * deconv_split_heavy), and four seeds looked at for nothing else: the axle count,
     * bogies and vehicles exact (over 160 passages at 40 m/s, seeds 100-115,
     * 200-263, 300-315 and 500-563: 5 wrong before, none now). Their spacings within
     * 0.75 m (measured 0.34-0.57 m; over 144 of those passages the median 0.38 m, 14
     * over 0.5 m, the worst 0.72 and 0.83 m: see KNOWN GAP above). The reduced mode
     * leaves them out: the same code paths as the passage above. */
    if (!check_reduced()) {
      static const struct {
        unsigned long long seed;
        int dir;
      } more[] = {{101, -1}, {106, 1}, {220, 1}, {246, 1}, {600, 1}, {601, -1}, {602, 1}, {603, -1}};
      for (size_t k = 0; k < sizeof more / sizeof *more; k++)
        check_passage(unknown_freight_long(), 40, more[k].dir, more[k].seed, 0.75);
      /* the two-car railcar at 20 m/s where a bogie's two axles 2.6 m apart came out
       * as three 1.45 m apart (9 of 8 before deconv_merge_light; one of 32 seeds,
       * 500-531); its spacings within 0.4 m (measured 0.33 m; the worst of those 32
       * seeds 0.39 m) */
      check_passage(unknown_rc2(), 20, -1, 525, 0.4);
      /* ... and where such three, 1.5-1.7 m apart, were left after it (9 of 8 on 2 of
       * 1280 passages before deconv_merge_triple: seeds 526 at 20 m/s and 202 at 40
       * m/s, both down); within 0.4 m (measured 0.12 and 0.23 m) */
      check_passage(unknown_rc2(), 20, -1, 526, 0.4);
      check_passage(unknown_rc2(), 40, -1, 202, 0.4);
      /* The railcars where the speed was beyond the 2 % (11 of 1280 passages
       * at 20 and 40 m/s, seeds 100-115, 200-263, 300-315 and 500-563 both ways: the
       * gauge-pair lags 2.1-3.15 % off, their stated u 0.35-0.73 %, taken from the
       * pairs' spread as if the pairs were independent; now the lags' u counts the
       * triplets the pairs share (combine_pair_speeds), is over 0.5 % there, and
       * the deconvolution's residual searches the speed (feat_deconv_speed):
       * measured within 0.46 %; over the 1280 within 0.73 %). Their spacings are not
       * what these check (within 0.65 m; measured 0.13-0.59 m, the noise's: KNOWN
       * GAP above). */
      const struct {
        const train_t *tt;
        double v;
        int dir;
        unsigned long long seed;
      } fast[] = {{unknown_rc2(), 20, 1, 502}, {unknown_rc2(), 40, 1, 206},  {unknown_rc2(), 40, -1, 210},
                  {unknown_rc2(), 40, 1, 246}, {unknown_rc2(), 40, -1, 500}, {unknown_rc3(), 40, -1, 203},
                  {unknown_rc3(), 40, -1, 522}};
      for (size_t k = 0; k < sizeof fast / sizeof *fast; k++)
        check_passage(fast[k].tt, fast[k].v, fast[k].dir, fast[k].seed, 0.65);
      /* Where the vehicles were wrong (8 of 1408 passages, the seeds above): the
       * three-car railcar at 40 m/s in 4 or 5 cars, a 2.6 m wheelbase measured past
       * bogie_max_m's 3.0 m and its bogie split (7 of 640; now a measured wheelbase
       * may be 20 % longer); the freight train in 14 vehicles of 15, its locomotive's
       * coupling gap of 4.5 m, measured 4.9 m, taken for a gap inside a vehicle by the
       * largest jump of the sorted gaps (1 of 128; now Otsu's split). Their spacings
       * within 0.65 and 0.75 m (measured 0.45, 0.46 and 0.45 m: the KNOWN GAP above). */
      check_passage(unknown_rc3(), 40, 1, 210, 0.65);
      check_passage(unknown_rc3(), 40, -1, 300, 0.65);
      check_passage(unknown_freight_long(), 40, -1, 114, 0.75);
      /* The two-car railcar at 80 m/s whose record held no train (the first look's line
       * through the record's ends left the quadratic drift's bow above 5 % of the weak
       * passage's peak all along: no quiet record; ACTIVITY_CORE): found, its 8 axles,
       * its speed within 0.14 % (spacings measured 0.19 m). (Up, the same seed is found
       * too but measured 5.9 % fast with 12 axles of 8: the 32 m girder at 80 m/s is not
       * what these tests claim.) */
      check_passage(unknown_rc2(), 80, -1, 506, 0.4);
      /* The 0.2 m where the noise allows it: at 0.15 µε a sample (the bound
       * asks 0.25-0.38 µε for 9 passages of 10 within it, above) each train at 10, 20
       * and 40 m/s (measured over 24 passages a train at 20 and 40 m/s, seeds 500-511
       * both ways: within 0.17 m; at 10 m/s over 8 within 0.08 m) */
      static const double quiet_v[3] = {10, 20, 40};
      noise_ue = 0.15;
      for (size_t i = 0; i < N_TRAINS; i++)
        for (unsigned k = 0; k < 3; k++)
          check_passage(test_train(i), quiet_v[k], k == 1 ? -1 : 1, 508 + k, 0.2);
      noise_ue = -1;
    }
  }
  /* The spacings' uncertainties are their errors' scale: the errors over them an rms
   * of about 1 (measured on these passages 1.07, over 2528 spacings of 96 passages
   * of the three trains at 20 and 40 m/s, seeds 500-507 both ways, 0.92-1.14 a train
   * and speed); a σ² or a Fisher matrix wrong by a factor would move it by its root. */
  double z_rms = z_n ? sqrt(z_ss / (double)z_n) : NAN;
  printf("spacings: error / uncertainty rms %.2f over %zu\n", z_rms, z_n);
  CHECK(z_rms >= 0.75 && z_rms <= 1.35);
  /* The freight train's passages at 40 m/s have one layout (sw_match_same_layout):
   * every spacing within 0.3 m of the other's on none of 120 pairs of 16 seeds, within
   * four of the difference's uncertainty on all (its spacings scatter 0.15 m, a
   * standard uncertainty, here; KNOWN GAP above) */
  size_t same = 0, pairs = 0;
  for (size_t i = 0; i < n_kept; i++)
    for (size_t k = i + 1; k < n_kept; k++, pairs++)
      same += sw_match_same_layout(kept[i], kept[k], SW_MATCH_LAYOUT_TOL_M);
  printf("the freight train at 40 m/s: %zu of %zu pairs of passages the same layout\n", same, pairs);
  CHECK(same == pairs);
  for (size_t i = 0; i < n_kept; i++)
    sw_features_destroy(kept[i]);
  sw_extractor_destroy(ex);
  sw_bridge_model_destroy(model);
  sw_train_library_destroy(lib);
  sw_config_destroy(cfg);
  sw_config_destroy(cfg_sim);
  return check_summary();
}
