/* Trains in no library, measured from the strain (issue 16): a freight train (a
 * Co'Co' locomotive and four-axle wagons) and a two-car railcar, simulated as axle
 * forces over a short span with bottom and top-slab gauges, at 10 to 80 m/s, default
 * noise and track irregularity. The extractor knows the built-in trains only; its
 * speed, axles, bogies, vehicles, stages and axle loads are checked against the
 * simulation's input.
 *
 * Run without arguments it checks the cases below; with arguments "TRAIN SPEED SEED0
 * NSEEDS [NOISE_UE [VERBOSE [IRREGULAR]]]" (TRAIN 0 the freight train, 1 the railcar)
 * it checks NSEEDS passages from seed SEED0, both ways in turn, and prints the
 * spacings' worst and rms (VERBOSE 1: every spacing's error, also at the true
 * speed), for exploring. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "sw_assess.h"
#include "sw_sim.h"
#include "unknown_trains.h"

/* the bridge (the short span) and the trains: unknown_trains.h */
static const char *bridge_yaml = UNKNOWN_SHORT_SPAN_YAML;

static sw_ctx_t ctx;
static sw_config_t *cfg_sim; /* the bridge and the test trains: for simulating */
static sw_config_t *cfg;     /* the bridge alone: the extractor knows no test train */
static sw_train_library_t *lib;
static sw_bridge_model_t *model;
static sw_extractor_t *ex;
static sw_profile_t *prof;
/* the record's noise (µε; the configuration's unless given on the command line) and
 * whether each spacing's error is printed (exploring) */
static double noise_ue = -1;
static int verbose = 0;
static int irregular = 1;

/* The record of one passage: the first axle BEFORE_S before the girder when it
 * starts, AFTER_S of free vibration and quiet record after the last axle leaves
 * (the trend is fitted on at least 2 s either side, the first mode on 1 s). */
#define BEFORE_S 3.5
#define AFTER_S 6.5

static sw_record_t *passage(const train_t *tt, double v, int dir, unsigned long long seed, double *t_enter) {
  sw_train_model_t *t = NULL;
  if (!CHECK_SETUP(sw_train_create(&ctx, cfg_sim, NULL, tt->name, SW_LOAD_NORMAL, &t), ctx.msg)) return NULL;
  const sw_span_model_t *sp = &model->spans[0];
  sw_sim_options_t o;
  sw_sim_options_default(cfg_sim, &o);
  o.trigger_distance_m = BEFORE_S * v;
  o.approach_m = o.trigger_distance_m + 1;
  o.window_s = BEFORE_S + (sp->length_m + t->length_m) / v + AFTER_S;
  /* the first axle reaches the entry bearing (past the overhang) */
  *t_enter = (o.trigger_distance_m + (dir > 0 ? sp->overhang_start_m : sp->overhang_end_m)) / v;
  sw_sim_t *s = NULL;
  const sw_sim_output_t *out = NULL;
  sw_record_t *r = NULL;
  if (CHECK_SETUP(sw_sim_create(&ctx, model, &o, t->n_axles, &s), ctx.msg) &&
      CHECK_SETUP(sw_sim_run(s, t, v, dir, irregular ? prof : NULL, &out), ctx.msg) &&
      CHECK_SETUP(sw_record_create(&ctx, sp->n_sensors, out->n_samples, &r), ctx.msg)) {
    snprintf(r->bridge, sizeof r->bridge, "%s", model->name);
    r->span = 1;
    snprintf(r->passage, sizeof r->passage, "test-%s-%g", tt->name, v);
    snprintf(r->start_utc, sizeof r->start_utc, "2026-11-03T08:00:00Z");
    r->rate_hz = out->rate_hz;
    size_t sel[16];
    for (size_t j = 0; j < sp->n_sensors; j++) {
      sel[j] = sp->sensors[j]->index;
      snprintf(r->channel[j], sizeof r->channel[j], "%s", sp->sensors[j]->id);
    }
    sw_synth_options_t so = {noise_ue >= 0 ? noise_ue : cfg->records.noise_ue, cfg->records.drift_ue,
                             cfg->records.offset_ue, seed};
    sw_sim_synthesize(out, sel, sp->n_sensors, &so, r->ue);
  }
  sw_sim_destroy(s);
  sw_train_destroy(t);
  return r;
}

/* The spacing errors of the passages checked: their squares' sum and count, the
 * worst (index 0 the freight train, 1 the railcar); and of each error over its
 * standard uncertainty (axle_spacing_u_m). */
static double sp_ss[2], sp_worst[2], z_ss;
static size_t sp_n[2], z_n;

/* One passage measured and checked against the train's definition. */
static void check_passage(const train_t *tt, double v, int dir, unsigned long long seed) {
  double ax[SW_MAX_AXLES], P[SW_MAX_AXLES];
  unsigned bog[SW_MAX_AXLES], veh[SW_MAX_AXLES];
  size_t na = train_truth(tt, ax, P, bog, veh);
  double t_enter = 0;
  sw_record_t *r = passage(tt, v, dir, seed, &t_enter);
  if (!r) return;
  sw_passage_features_t *f = NULL;
  if (!CHECK_SETUP(sw_extract_features(&ctx, ex, r, SW_PERIOD_UNIT_MONTH, &f), ctx.msg)) {
    sw_record_destroy(r);
    return;
  }
  const double L = model->spans[0].span_m;
  double min_gap = INFINITY;
  for (size_t a = 1; a < na; a++)
    min_gap = fmin(min_gap, ax[a] - ax[a - 1]);
  double t_leave = t_enter + (ax[na - 1] + L) / v;
  /* the worst spacing and load errors over the axles found */
  double e_sp = 0, e_P = 0, sumP = 0, sumPt = 0;
  size_t bad_bogie = 0, bad_vehicle = 0;
  size_t it = tt == unknown_dmu2();
  if (f->n_axles == na) {
    for (size_t a = 0; a < na; a++) {
      if (a) {
        double e = (f->axle_m[a] - f->axle_m[a - 1]) - (ax[a] - ax[a - 1]);
        e_sp = fmax(e_sp, fabs(e));
        sp_ss[it] += e * e;
        sp_n[it]++;
        CHECK(f->axle_spacing_u_m[a] > 0 && f->axle_spacing_u_m[a] < 1);
        if (f->axle_spacing_u_m[a] > 0) {
          z_ss += e * e / (f->axle_spacing_u_m[a] * f->axle_spacing_u_m[a]);
          z_n++;
        }
        if (verbose)
          printf("  spacing %2zu: true %6.2f m, err %+.3f m, at the true speed %+.3f m\n", a,
                 ax[a] - ax[a - 1], e,
                 (f->axle_m[a] - f->axle_m[a - 1]) * v / f->speed_mps - (ax[a] - ax[a - 1]));
      }
      e_P = fmax(e_P, fabs(f->axle_load_N[a] - P[a]) / P[a]);
      sumP += f->axle_load_N[a];
      sumPt += P[a];
      bad_bogie += f->axle_bogie[a] != bog[a];
      bad_vehicle += f->axle_vehicle[a] != veh[a];
    }
  }
  printf("%-4s %4.0f m/s %+d: %-7s %7.3f ± %.3f m/s (%+.2f %%), dir %+d, %u axles (%zu), spacing err "
         "%.3f m, %u vehicles (%u), enter %+.3f s, leave %+.3f s, loads worst %.1f %%, mean %+.2f %%, "
         "load index %.1f kN [%s]\n",
         tt->name, v, dir, f->train, f->speed_mps, f->speed_u_mps, 100 * (f->speed_mps - v) / v, f->direction,
         f->n_axles, na, e_sp, f->n_vehicles, veh[na - 1] + 1, f->t_enter_s - t_enter, f->t_leave_s - t_leave,
         100 * e_P, sumPt > 0 ? 100 * (sumP - sumPt) / sumPt : NAN, f->load_index, f->method);
  CHECK_STR(f->train, SW_TRAIN_UNKNOWN);
  CHECK_CONTAINS(f->method, "measured");
  /* the 2 % at every speed. At 80 m/s the lags on this short span are 12-25
   * samples and the girder's first mode is in them (the railcar's pairs 63-114 m/s
   * without noise, 6 % low combined); where they leave the speed uncertain by more
   * than 0.5 % the deconvolution's own fit of the speed replaces them (measured over
   * the nine seeds at 80 m/s here: the railcar -0.13 to +0.12 %, the freight train
   * -0.03 to +0.04 %; -0.1 to +0.9 % and -0.9 to +0.4 % before the kernels had the
   * rail's load spreading at the girder's ends and the modes' response in them).
   * There the uncertainty (k = 2) must also cover the error. */
  CHECK(isfinite(f->speed_u_mps) && f->speed_u_mps >= 0);
  CHECK_REL(f->speed_mps, v, 0.02);
  if (v <= 40)
    CHECK(f->speed_u_mps < 0.02 * v);
  else
    CHECK_ABS(f->speed_mps, v, 2 * f->speed_u_mps);
  CHECK(f->direction == dir);
  /* stages within the time of the shortest axle spacing, at every speed (at 80 m/s
   * measured: the freight train 0 and -2 ms against 22.5 ms, the railcar 0 and -1
   * ms against 32.5 ms, +-6 ms with the lags' speed; the freight train's first axle
   * was 0.52 s late when only the kinks found its axles) */
  CHECK_ABS(f->t_enter_s, t_enter, min_gap / v);
  CHECK_ABS(f->t_leave_s, t_leave, min_gap / v);
  /* The axles are all found up to 80 m/s, by deconvolution of the strain of all ten
   * gauges (the layout fit of four gauges found the railcar's 4 of 8 at 80 m/s). The
   * spacings within the 0.2 m at every speed (measured on these seeds: at 10,
   * 20 and 40 m/s the freight train's 0.033, 0.083 and 0.072 m, the railcar's 0.030,
   * 0.044 and 0.038 m; at 80 m/s 0.076-0.103 m and 0.021-0.134 m, their rms over
   * eight seeds 0.037 and 0.032 m, checked within 0.06 m; 0.161 and 0.168 m, 0.045
   * and 0.040 m before the axles were polished together, deconv_polish). Measured
   * with this file's arguments over 32 other seeds each (100-131 and 200-231, both
   * ways): at 80 m/s the worst 0.115 and 0.117 m (freight), 0.111 and 0.168 m
   * (railcar), rms 0.035-0.038 m, and over 64 more each (300-363, 400-463)
   * 0.116-0.140 m and 0.126-0.129 m (before the polish 3 freight passages of 192 at
   * 0.21-0.26 m); at 10-40 m/s the freight train's within 0.151 m, the railcar's
   * within 0.172 m (rms 0.019-0.038 m), where two passages of 192 were at 0.214 and
   * 0.201 m before the speed of lags of few pairs was probed (below, main). What
   * took them there from 0.27-0.29 m at 80 m/s (32 seeds,
   * rms 0.071 and 0.076 m; checked within 0.3 m before): the kernels' rail load
   * spreading at the girder's ends (the speed had been fitted +0.25 to +0.34 % fast
   * without noise, the freight train's wheelbases 0.02 m short; worst 0.22 and 0.25
   * m with it alone) and, where the lags leave the speed uncertain, the modes under
   * the low-pass in the kernels instead of projected out (the projection took most of
   * the quasi-static strain with it). An isolated 15 t axle's place cannot be known
   * better than 0.028 m (rms, the Cramér-Rao bound of its kernels against 0.5 µε of
   * noise a sample at 80 m/s), a spacing's 0.04 m. */
  CHECK(f->n_axles == na);
  if (f->n_axles == na) {
    CHECK(e_sp <= 0.2);
    sp_worst[it] = fmax(sp_worst[it], e_sp);
    CHECK(bad_bogie == 0);
    CHECK(bad_vehicle == 0);
    CHECK(f->n_vehicles == veh[na - 1] + 1);
  }
  /* (the railcar's loads at 80 m/s were 3.2-4.1 % heavy on the mean over eight seeds
   * before the weighing took the girder's first mode out; then within 0.73 %, now 0.64 %) */
  if (f->n_axles == na) {
    /* loads: the mean within 3 % (the quasi-static fit of the whole passage; the
     * bridge's vibration at 20 m/s is a few per cent of the strain), each axle
     * within 25 % (the spacing errors above trade load between a bogie's axles) */
    CHECK(e_P <= 0.25);
    CHECK_REL(sumP, sumPt, 0.03);
    CHECK_REL(f->load_index, sumPt / (double)na / 1e3, 0.03);
  }
  sw_features_destroy(f);
  sw_record_destroy(r);
}

/* Eight more seeds at 80 m/s, both ways, and the spacings' rms over them. */
static void eight_more_seeds(void) {
  memset(sp_ss, 0, sizeof sp_ss);
  memset(sp_n, 0, sizeof sp_n);
  memset(sp_worst, 0, sizeof sp_worst);
  for (unsigned s = 0; s < 8; s++) {
    check_passage(unknown_freight_short(), 80, s % 2 ? -1 : 1, 30 + s);
    check_passage(unknown_dmu2(), 80, s % 2 ? -1 : 1, 40 + s);
  }
  for (size_t it = 0; it < 2; it++) {
    double rms = sp_n[it] ? sqrt(sp_ss[it] / (double)sp_n[it]) : NAN;
    printf("%s at 80 m/s over eight seeds: spacings worst %.3f m, rms %.3f m\n", it ? "DMU2" : "FRT",
           sp_worst[it], rms);
    CHECK(rms <= 0.06);
  }
}

int main(int argc, char **argv) {
  sw_ctx_init(&ctx);
  static char yaml_sim[16384];
  snprintf(yaml_sim, sizeof yaml_sim, "%strains:\n", bridge_yaml);
  train_yaml(unknown_freight_short(), yaml_sim, sizeof yaml_sim);
  train_yaml(unknown_dmu2(), yaml_sim, sizeof yaml_sim);
  if (!CHECK_SETUP(sw_config_load_string(&ctx, yaml_sim, strlen(yaml_sim), "test-sim", &cfg_sim), ctx.msg) ||
      !CHECK_SETUP(sw_config_load_string(&ctx, bridge_yaml, strlen(bridge_yaml), "test", &cfg), ctx.msg) ||
      !CHECK_SETUP(sw_train_library_load(&ctx, &lib), ctx.msg) ||
      !CHECK_SETUP(sw_bridge_model_create(&ctx, cfg, NULL, 0, &model), ctx.msg) ||
      !CHECK_SETUP(sw_profile_create(&ctx, cfg->irregularity.spectrum, cfg->irregularity.min_wavelength_m,
                                     cfg->irregularity.max_wavelength_m, -600, 600, 0.1, 1, &prof),
                   ctx.msg))
    return check_summary();
  sw_feature_options_t fo;
  sw_feature_options_default(&fo);
  /* the longest record: the freight train at 10 m/s, 23.5 s */
  if (!CHECK_SETUP(sw_extractor_create(&ctx, model, lib, &fo, 7000, &ex), ctx.msg)) return check_summary();
  if (argc >= 5) {
    /* exploring: "TRAIN SPEED SEED0 NSEEDS [NOISE_UE [VERBOSE\n     * [IRREGULAR]]]" (TRAIN 0 the freight
     * train, 1 the railcar), seeds SEED0... both ways in turn */
    const train_t *tt = atoi(argv[1]) ? unknown_dmu2() : unknown_freight_short();
    if (argc >= 6) noise_ue = atof(argv[5]);
    if (argc >= 7) verbose = atoi(argv[6]);
    if (argc >= 8) irregular = atoi(argv[7]);
    unsigned long long s0 = (unsigned long long)atoll(argv[3]);
    int ns = atoi(argv[4]);
    for (int s = 0; s < ns; s++)
      check_passage(tt, atof(argv[2]), s % 2 ? -1 : 1, s0 + (unsigned long long)s);
    size_t it = tt == unknown_dmu2();
    printf("%s at %s m/s over %d seeds from %llu: spacings worst %.3f m, rms %.3f m\n", tt->name, argv[2], ns,
           s0, sp_worst[it], sp_n[it] ? sqrt(sp_ss[it] / (double)sp_n[it]) : NAN);
    return check_summary();
  }
  const double speeds[] = {10, 20, 40, 80};
  for (size_t i = 0; i < 4; i++) {
    check_passage(unknown_freight_short(), speeds[i], i == 2 ? -1 : 1, 10 + i);
    check_passage(unknown_dmu2(), speeds[i], i == 1 ? -1 : 1, 20 + i);
  }
  /* eight more seeds at 80 m/s, both ways: every check above, and the spacings' rms
   * (measured 0.037 and 0.032 m; 0.075 and 0.077 m before the kernels had the rail's
   * load spreading and the modes, 0.045 and 0.040 m before the polish). The reduced mode (SW_VALGRIND=1)
   * leaves them out: the same code paths as the four speeds above, statistics only. */
  if (!check_reduced()) eight_more_seeds();
  /* two passages whose lags' speed was off by 0.60 and 0.98 % (u 0.50 and 0.22 %),
   * their spacings 0.214 and 0.201 m before the deconvolution probed the speed of
   * lags of so few pairs (DECONV_SPEED_FEW) */
  if (!check_reduced()) {
    check_passage(unknown_dmu2(), 40, 1, 220);
    check_passage(unknown_dmu2(), 20, 1, 212);
    /* a freight passage at 80 m/s whose front bogie of a wagon the refinement left
     * 0.2-0.26 m back (a spacing 0.262 m off, its squared residual more than at the
     * true places) before the axles were moved together at the end (deconv_polish):
     * 0.116 m */
    check_passage(unknown_freight_short(), 80, -1, 101);
  }
  /* the spacings' uncertainties are their errors' scale (see tests/test_unknown_long.c):
   * the errors over them an rms of about 1 (measured here 1.13; over 2560 spacings of
   * 128 other passages 1.02-1.27 a train and speed, the railcar's at 40 m/s 1.61) */
  double z_rms = z_n ? sqrt(z_ss / (double)z_n) : NAN;
  printf("spacings: error / uncertainty rms %.2f over %zu\n", z_rms, z_n);
  CHECK(z_rms >= 0.75 && z_rms <= 1.5);
  sw_extractor_destroy(ex);
  sw_profile_destroy(prof);
  sw_bridge_model_destroy(model);
  sw_train_library_destroy(lib);
  sw_config_destroy(cfg);
  sw_config_destroy(cfg_sim);
  return check_summary();
}
