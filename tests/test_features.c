/* Passage features against the simulator's truth: speed, direction, axles and
 * train for every built-in train; stages; first frequency, damping and strain mode
 * shape from the free vibration; faulty channels; the records turned away. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "sw_assess.h"
#include "sw_sim.h"

static sw_ctx_t ctx;
static sw_config_t *cfg;
static sw_train_library_t *lib;
static sw_bridge_model_t *model;
static sw_extractor_t *ex;
static sw_profile_t *prof;

/* Simulates one passage over span 2 of the preset and builds its record. */
static sw_record_t *passage(const char *train, double v, int dir, double noise, unsigned long long seed,
                            sw_sim_output_t *truth_out, size_t *n_axles) {
  sw_train_model_t *t = NULL;
  if (sw_train_create(&ctx, cfg, lib, train, SW_LOAD_NORMAL, &t) != SW_OK) return NULL;
  sw_sim_options_t o;
  sw_sim_options_default(cfg, &o);
  /* reduced mode (check.h): 24 s records instead of the configured 40 s: the train
   * has left span 2 after about 8 s and the free vibration (2 % damping at 8 Hz) has
   * decayed to e⁻⁵ within 5 s more; the dropout of test_faults (samples 8000-8200)
   * still lies inside */
  if (check_reduced()) o.window_s = 24.0;
  sw_sim_t *s = NULL;
  const sw_sim_output_t *out = NULL;
  sw_record_t *r = NULL;
  if (sw_sim_create(&ctx, model, &o, t->n_axles, &s) == SW_OK &&
      sw_sim_run(s, t, v, dir, prof, &out) == SW_OK) {
    const sw_span_model_t *sp = &model->spans[1];
    if (sw_record_create(&ctx, sp->n_sensors, out->n_samples, &r) == SW_OK) {
      snprintf(r->bridge, sizeof r->bridge, "%s", model->name);
      r->span = 2;
      snprintf(r->passage, sizeof r->passage, "test-%s-%g", train, v);
      snprintf(r->start_utc, sizeof r->start_utc, "2026-11-03T08:00:00Z");
      r->rate_hz = out->rate_hz;
      snprintf(r->train, sizeof r->train, "%s", train);
      r->speed_mps = v;
      size_t sel[64];
      for (size_t j = 0; j < sp->n_sensors; j++) {
        sel[j] = sp->sensors[j]->index;
        snprintf(r->channel[j], sizeof r->channel[j], "%s", sp->sensors[j]->id);
      }
      sw_synth_options_t so = {noise, noise > 0 ? 2.0 : 0, noise > 0 ? 5.0 : 0, seed};
      sw_sim_synthesize(out, sel, sp->n_sensors, &so, r->ue);
      if (truth_out) {
        *truth_out = *out; /* scalars only are used */
        truth_out->strain = NULL;
      }
      if (n_axles) *n_axles = t->n_axles;
    }
  }
  sw_sim_destroy(s);
  sw_train_destroy(t);
  return r;
}

static double mac(const sw_passage_features_t *f, const sw_span_model_t *sp) {
  double num = 0, d1 = 0, d2 = 0;
  for (size_t c = 0; c < f->n_sensors; c++) {
    if (f->sensor[c].faulty) continue;
    double a = f->sensor[c].mode_amp, b = sp->mode_strain[c * sp->n_modes];
    num += a * b;
    d1 += a * a;
    d2 += b * b;
  }
  return num * num / (d1 * d2);
}

/* Every built-in train, both directions, default noise: the speed within 0.5 %
 * (issue 4), the axle count exact, the train named. */
static void test_trains(void) {
  const char *trains[] = {"CRH2",    "CRH380A", "HSLM-A1", "HSLM-A2", "HSLM-A3", "HSLM-A4",
                          "HSLM-A5", "HSLM-A6", "HSLM-A7", "HSLM-A8", "HSLM-A9", "HSLM-A10"};
  for (size_t i = 0; i < sizeof trains / sizeof trains[0]; i++) {
    /* reduced mode (check.h): CRH2, CRH380A, HSLM-A1 and HSLM-A10, both directions,
     * 72-82.5 m/s */
    if (check_reduced() && i > 2 && i < 11) continue;
    double v = 72.0 + (double)(i % 6) * 2.1; /* across the default 72-83 m/s band */
    int dir = i % 2 ? -1 : 1;
    size_t na = 0;
    sw_record_t *r = passage(trains[i], v, dir, 0.5, 100 + i, NULL, &na);
    CHECK(r != NULL);
    if (!r) continue;
    sw_passage_features_t *f = NULL;
    sw_status_t st = sw_extract_features(&ctx, ex, r, SW_PERIOD_UNIT_MONTH, &f);
    CHECK(st == SW_OK);
    if (st != SW_OK) {
      fprintf(stderr, "%s: %s\n", trains[i], ctx.msg);
      sw_record_destroy(r);
      continue;
    }
    printf("%-8s %5.1f m/s dir %+d: found %-8s %.3f m/s (%+.3f %%), %u axles (%zu), load %.1f kN\n",
           trains[i], v, dir, f->train, f->speed_mps, 100 * (f->speed_mps - v) / v, f->n_axles, na,
           f->load_index);
    CHECK_STR(f->train, trains[i]);
    CHECK_REL(f->speed_mps, v, 0.005);
    CHECK(f->n_axles == na);
    CHECK(f->direction == dir);
    CHECK(!f->train_disagrees);
    sw_features_destroy(f);
    sw_record_destroy(r);
  }
}

/* Stages, first mode and load against the truth: noise-free f1 within 0.1 % of
 * the model, with default noise within 0.5 %; damping within 20 %; MAC > 0.99
 * where the free vibration is not weak. 68 m/s is a resonance of the 25 m cars
 * (strong free vibration), 80 m/s lies near a cancellation (weak). */
static void test_free_vibration(void) {
  const sw_span_model_t *sp = &model->spans[1];
  const double f1 = sp->freq_hz[0], zeta = sp->damping_ratio;
  struct {
    double v, noise;
    int dir;
  } cases[] = {{68, 0, 1}, {68, 0.5, 1}, {68, 0.5, -1}, {75, 0.5, 1}, {80, 0, 1}};
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
    /* reduced mode (check.h): strong free vibration without and with noise (the
     * other direction), and the weak one */
    if (check_reduced() && (i == 1 || i == 3)) continue;
    sw_sim_output_t tr;
    sw_record_t *r = passage("CRH2", cases[i].v, cases[i].dir, cases[i].noise, 7 + i, &tr, NULL);
    CHECK(r != NULL);
    if (!r) continue;
    sw_passage_features_t *f = NULL;
    CHECK(sw_extract_features(&ctx, ex, r, SW_PERIOD_UNIT_MONTH, &f) == SW_OK);
    if (!f) {
      fprintf(stderr, "%s\n", ctx.msg);
      sw_record_destroy(r);
      continue;
    }
    double m = mac(f, sp);
    printf("CRH2 %.0f m/s noise %.1f: f1 %.4f Hz (%+.3f %%), zeta %.4f, MAC %.5f, weak %d, snr %.1f dB\n",
           cases[i].v, cases[i].noise, f->f1_hz, 100 * (f->f1_hz - f1) / f1, f->damping_ratio, m,
           f->free_weak, f->free_snr_db);
    if (!f->free_weak) {
      CHECK_REL(f->f1_hz, f1, cases[i].noise == 0 ? 0.001 : 0.005);
      CHECK_REL(f->damping_ratio, zeta, 0.2);
      CHECK(m > 0.99);
    }
    if (cases[i].noise == 0 && cases[i].v == 68) CHECK(!f->free_weak);
    /* stages: the first axle reaches span 2's entry bearing when the truth says the
     * train reaches the bridge plus the girders before it */
    double before = cases[i].dir > 0 ? model->spans[0].length_m + cfg->bridge.joint_gap_m
                                     : model->spans[2].length_m + cfg->bridge.joint_gap_m;
    double t_enter = tr.t_enter_s + before / cases[i].v;
    CHECK_ABS(f->t_enter_s, t_enter, 0.01); /* 10 ms: under a metre at line speed */
    /* load: the mean axle load of CRH2 at normal load, within 2 % */
    sw_train_model_t *t = NULL;
    CHECK_SETUP(sw_train_create(&ctx, cfg, lib, "CRH2", SW_LOAD_NORMAL, &t), ctx.msg);
    double P = 0;
    for (size_t a = 0; t && a < t->n_axles; a++)
      P += t->axle_load_N[a] / (double)t->n_axles;
    CHECK_REL(f->load_index, P / 1e3, 0.02);
    sw_train_destroy(t);
    sw_features_destroy(f);
    sw_record_destroy(r);
  }
}

/* Faulty channels are marked and left out; too few usable sensors reject. */
static void test_faults(void) {
  sw_record_t *r = passage("CRH2", 78, 1, 0.5, 3, NULL, NULL);
  CHECK(r != NULL);
  if (!r) return;
  size_t n = r->n_samples, nc = r->n_channels;
  double hi = -INFINITY;
  for (size_t k = 0; k < n; k++)
    hi = fmax(hi, r->ue[k * nc + 9]);
  for (size_t k = 0; k < n; k++) {
    r->ue[k * nc + 2] = 12.5;                                       /* S03 flat */
    if (r->ue[k * nc + 9] > hi - 2.0) r->ue[k * nc + 9] = hi - 2.0; /* S10 clipped 2 ue below its peak */
    if (k > 8000 && k < 8200) r->ue[k * nc + 20] = 0.0;             /* S21 drops out for 0.5 s */
    r->ue[k * nc + 5] += 16000.0; /* S06 broken: its reading 16 000 ue off, its noise and train kept */
  }
  sw_passage_features_t *f = NULL;
  CHECK(sw_extract_features(&ctx, ex, r, SW_PERIOD_UNIT_MONTH, &f) == SW_OK);
  if (f) {
    CHECK(f->sensor[2].faulty);
    CHECK_CONTAINS(f->sensor[2].fault, "flat");
    CHECK(f->sensor[9].faulty);
    CHECK_CONTAINS(f->sensor[9].fault, "clipped");
    CHECK(f->sensor[20].faulty);
    CHECK_CONTAINS(f->sensor[20].fault, "dropout");
    CHECK(f->sensor[5].faulty);
    CHECK_CONTAINS(f->sensor[5].fault, "out of range: reads 160");
    size_t bad = 0;
    for (size_t c = 0; c < nc; c++)
      bad += f->sensor[c].faulty;
    CHECK(bad == 4);
    CHECK(isnan(f->sensor[2].peak_ue));
    CHECK_STR(f->train, "CRH2");
    sw_features_destroy(f);
  }
  /* most sensors flat: rejected, naming them */
  for (size_t k = 0; k < n; k++)
    for (size_t c = 0; c < 20; c++)
      r->ue[k * nc + c] = 1.0;
  CHECK(sw_extract_features(&ctx, ex, r, SW_PERIOD_UNIT_MONTH, &f) == SW_EDATA);
  CHECK_CONTAINS(ctx.msg, "sensors usable");
  sw_record_destroy(r);
}

/* Records turned away, each with its reason. */
static void test_rejections(void) {
  sw_record_t *r = passage("CRH2", 78, 1, 0.5, 4, NULL, NULL);
  CHECK(r != NULL);
  if (!r) return;
  sw_passage_features_t *f = NULL;
  size_t n = r->n_samples, nc = r->n_channels;
  /* no train: only the quiet part of the record */
  sw_record_t cut = *r; /* the same samples, fewer of them */
  sw_record_t *q = &cut;
  q->n_samples = 2000; /* the first 5 s, before the train */
  CHECK(sw_extract_features(&ctx, ex, q, SW_PERIOD_UNIT_MONTH, &f) == SW_EDATA);
  CHECK_CONTAINS(ctx.msg, "no train");
  /* cut while the train is on the span */
  q->n_samples = 3200; /* 8 s: the train is still on span 2 */
  CHECK(sw_extract_features(&ctx, ex, q, SW_PERIOD_UNIT_MONTH, &f) == SW_EDATA);
  CHECK_CONTAINS(ctx.msg, "shorter than one passage");
  q->n_samples = 400; /* one second */
  CHECK(sw_extract_features(&ctx, ex, q, SW_PERIOD_UNIT_MONTH, &f) == SW_EDATA);
  CHECK_CONTAINS(ctx.msg, "shorter than one passage");
  /* unknown sensor, wrong bridge, wrong span, rate mismatch */
  char keep[SW_ID_MAX];
  snprintf(keep, sizeof keep, "%s", r->channel[4]);
  snprintf(r->channel[4], sizeof r->channel[4], "S99");
  CHECK(sw_extract_features(&ctx, ex, r, SW_PERIOD_UNIT_MONTH, &f) == SW_EDATA);
  CHECK_CONTAINS(ctx.msg, "unknown sensor column 'S99'");
  snprintf(r->channel[4], sizeof r->channel[4], "%s", keep);
  r->span = 1;
  CHECK(sw_extract_features(&ctx, ex, r, SW_PERIOD_UNIT_MONTH, &f) == SW_EDATA);
  CHECK_CONTAINS(ctx.msg, "no sensors");
  r->span = 2;
  r->rate_hz = 500;
  CHECK(sw_extract_features(&ctx, ex, r, SW_PERIOD_UNIT_MONTH, &f) == SW_EDATA);
  CHECK_CONTAINS(ctx.msg, "sample-rate mismatch");
  r->rate_hz = 400;
  snprintf(r->bridge, sizeof r->bridge, "other-bridge");
  CHECK(sw_extract_features(&ctx, ex, r, SW_PERIOD_UNIT_MONTH, &f) == SW_EDATA);
  CHECK_CONTAINS(ctx.msg, "other-bridge");
  (void)n;
  (void)nc;
  sw_record_destroy(r);
}

/* Half the gauges read the other way round (wired reversed, or declared on the
 * wrong fibre): a mean of signed strains cancels (the old detector said "no train"),
 * the energy does not. The passage is found, the train recognised at the same speed
 * as from the untouched record, and exactly the reversed gauges are marked, their
 * extreme negative. */
static void test_reversed_gauges(void) {
  sw_record_t *r = passage("CRH2", 76, 1, 0.5, 41, NULL, NULL);
  CHECK(r != NULL);
  if (!r) return;
  size_t n = r->n_samples, nc = r->n_channels;
  sw_passage_features_t *f0 = NULL, *f = NULL;
  CHECK(sw_extract_features(&ctx, ex, r, SW_PERIOD_UNIT_MONTH, &f0) == SW_OK);
  for (size_t k = 0; k < n; k++)
    for (size_t c = 0; c < nc; c += 2)
      r->ue[k * nc + c] = -r->ue[k * nc + c];
  /* the signed mean over the gauges now nearly cancels: what fooled the old detector */
  double mean_peak = 0, chan_peak = 0;
  for (size_t k = 0; k < n; k++) {
    double m = 0;
    for (size_t c = 0; c < nc; c++) {
      m += r->ue[k * nc + c] / (double)nc;
      chan_peak = fmax(chan_peak, fabs(r->ue[k * nc + c]));
    }
    mean_peak = fmax(mean_peak, fabs(m));
  }
  CHECK(mean_peak < 0.15 * chan_peak);
  sw_status_t st = sw_extract_features(&ctx, ex, r, SW_PERIOD_UNIT_MONTH, &f);
  CHECK(st == SW_OK);
  if (st != SW_OK) fprintf(stderr, "reversed gauges: %s\n", ctx.msg);
  if (f && f0) {
    CHECK_STR(f->train, "CRH2");
    CHECK_REL(f->speed_mps, f0->speed_mps, 0.002);
    CHECK_ABS(f->t_enter_s, f0->t_enter_s, 0.01);
    /* a gauge is marked when its reading is clear: here every gauge with a peak
     * above 3 ue (the noise is 0.5 ue); a reversed gauge marked is used turned
     * round, its peak as untouched */
    size_t marked = 0, clear = 0, wrong = 0;
    for (size_t c = 0; c < nc; c++) {
      CHECK(!f0->sensor[c].sign_disagrees);
      bool reversed = c % 2 == 0, big = fabs(f0->sensor[c].peak_ue) > 3;
      marked += f->sensor[c].sign_disagrees;
      clear += reversed && big;
      if (f->sensor[c].sign_disagrees != reversed && (big || !reversed)) wrong++;
      if (f->sensor[c].sign_disagrees) CHECK_REL(f->sensor[c].peak_ue, f0->sensor[c].peak_ue, 0.02);
    }
    printf("reversed gauges: %zu marked (%zu reversed with a clear reading), %zu wrong; speed %.3f m/s "
           "(untouched %.3f)\n",
           marked, clear, wrong, f->speed_mps, f0->speed_mps);
    CHECK(wrong == 0);
    CHECK(clear >= nc / 4);
  }
  sw_features_destroy(f);
  sw_features_destroy(f0);
  sw_record_destroy(r);
}

/* Channels of other kinds ride along: a displacement and a temperature channel are
 * summarised (quiet median, mean, largest departure) and do not count as gauges. */
static void test_aux_channels(void) {
  sw_record_t *r0 = passage("CRH2", 74, -1, 0.5, 43, NULL, NULL), *r = NULL;
  CHECK(r0 != NULL);
  if (!r0) return;
  size_t n = r0->n_samples, nc = r0->n_channels;
  CHECK_SETUP(sw_record_create(&ctx, nc + 2, n, &r), ctx.msg);
  snprintf(r->bridge, sizeof r->bridge, "%s", r0->bridge);
  r->span = r0->span;
  snprintf(r->passage, sizeof r->passage, "%s", r0->passage);
  snprintf(r->start_utc, sizeof r->start_utc, "%s", r0->start_utc);
  r->rate_hz = r0->rate_hz;
  /* D01 first, T01 in the middle: the strain channels keep their order */
  snprintf(r->channel[0], SW_ID_MAX, "D01");
  r->kind[0] = SW_KIND_DISPLACEMENT;
  size_t tpos = 1 + nc / 2;
  for (size_t c = 0, o = 1; c < nc; c++, o++) {
    if (o == tpos) o++;
    snprintf(r->channel[o], SW_ID_MAX, "%s", r0->channel[c]);
  }
  snprintf(r->channel[tpos], SW_ID_MAX, "T01");
  r->kind[tpos] = SW_KIND_TEMPERATURE;
  double dt = 1.0 / r->rate_hz;
  for (size_t k = 0; k < n; k++) {
    for (size_t c = 0, o = 1; c < nc; c++, o++) {
      if (o == tpos) o++;
      r->ue[k * (nc + 2) + o] = r0->ue[k * nc + c];
    }
    /* the displacement: 3.0 mm quiet, -1.5 mm between 10 and 12 s; 21.5 °C throughout */
    double t = (double)k * dt;
    r->ue[k * (nc + 2)] = t >= 10 && t < 12 ? -1.5 : 3.0;
    r->ue[k * (nc + 2) + tpos] = 21.5;
  }
  sw_passage_features_t *f0 = NULL, *f = NULL;
  CHECK(sw_extract_features(&ctx, ex, r0, SW_PERIOD_UNIT_MONTH, &f0) == SW_OK);
  sw_status_t st = sw_extract_features(&ctx, ex, r, SW_PERIOD_UNIT_MONTH, &f);
  CHECK(st == SW_OK);
  if (st != SW_OK) fprintf(stderr, "aux channels: %s\n", ctx.msg);
  if (f && f0) {
    CHECK(f->n_sensors == nc);
    CHECK(f->n_aux == 2);
    CHECK_STR(f->train, f0->train);
    CHECK_ABS(f->speed_mps, f0->speed_mps, 1e-9);
    for (size_t c = 0; c < nc; c++)
      CHECK_STR(f->sensor[c].id, f0->sensor[c].id);
    if (f->n_aux == 2) {
      CHECK_STR(f->aux[0].id, "D01");
      CHECK(f->aux[0].kind == SW_KIND_DISPLACEMENT);
      CHECK_ABS(f->aux[0].quiet_median, 3.0, 1e-12);
      /* the passage (enter - 0.2 s to leave + 0.2 s) holds the dip if it spans 10-12 s */
      double a = f->t_enter_s - 0.2, b = f->t_leave_s + 0.2;
      double lo = fmax(a, 10.0), hi = fmin(b, 12.0);
      double want_mean = hi > lo ? (3.0 * (b - a - (hi - lo)) - 1.5 * (hi - lo)) / (b - a) : 3.0;
      CHECK_ABS(f->aux[0].mean, want_mean, 0.02);
      CHECK_ABS(f->aux[0].peak, hi > lo ? -1.5 : 3.0, 1e-12);
      CHECK_STR(f->aux[1].id, "T01");
      CHECK(f->aux[1].kind == SW_KIND_TEMPERATURE);
      CHECK_ABS(f->aux[1].mean, 21.5, 1e-12);
      CHECK_ABS(f->aux[1].quiet_median, 21.5, 1e-12);
    }
    /* the girder's temperature: the one temperature channel's level; none without it */
    CHECK_ABS(f->temperature_c, 21.5, 1e-12);
    CHECK_STR(f->temperature_source, "channels");
    CHECK(isnan(f0->temperature_c) && f0->temperature_source[0] == '\0');
  }
  sw_features_destroy(f);
  /* a header temperature wins over the channels */
  r->temperature_c = 19.25;
  f = NULL;
  CHECK(sw_extract_features(&ctx, ex, r, SW_PERIOD_UNIT_MONTH, &f) == SW_OK);
  if (f) {
    CHECK(f->temperature_c == 19.25);
    CHECK_STR(f->temperature_source, "header");
  }
  sw_features_destroy(f);
  sw_features_destroy(f0);
  sw_record_destroy(r);
  sw_record_destroy(r0);
}

/* A logger's long file: three passages with quiet record between them, one record
 * of 3 x 24 s + 4 x 30 s; split into three ranges, each holding its whole passage
 * with quiet record around it, each then extracted as its own record (train and
 * speed as from the passage's own record). Cut inside the third passage, the third
 * range reaches the file's end and its extraction turns it away. */
/* The drift of record r's channels as lines: lead[c] + slope[c] k through the means
 * of its first q samples and of the e - q samples before sample e. */
static void own_drift(const sw_record_t *r, size_t q, size_t e, double *lead, double *slope) {
  size_t nc = r->n_channels;
  for (size_t c = 0; c < nc; c++) {
    double a = 0, b = 0;
    for (size_t k = 0; k < q; k++) {
      a += r->ue[k * nc + c] / (double)q;
      b += r->ue[(e - q + k) * nc + c] / (double)q;
    }
    slope[c] = e > q ? (b - a) / (double)(e - q) : 0.0;
    lead[c] = a - slope[c] * 0.5 * (double)(q - 1);
  }
}

static void test_split(void) {
  sw_record_t *p[3] = {NULL, NULL, NULL}, *r = NULL;
  const double v[3] = {72, 78, 82.5};
  sw_sim_output_t tr[3];
  for (int i = 0; i < 3; i++) {
    p[i] = passage(i == 1 ? "CRH380A" : "CRH2", v[i], i == 1 ? -1 : 1, 0.5, 60 + (unsigned)i, &tr[i], NULL);
    CHECK(p[i] != NULL);
    if (!p[i]) goto done;
  }
  size_t nc = p[0]->n_channels, gap = (size_t)(30 * p[0]->rate_hz), total = 4 * gap, off[3];
  for (int i = 0; i < 3; i++)
    total += p[i]->n_samples;
  CHECK_SETUP(sw_record_create(&ctx, nc, total, &r), ctx.msg);
  snprintf(r->bridge, sizeof r->bridge, "%s", p[0]->bridge);
  r->span = p[0]->span;
  snprintf(r->passage, sizeof r->passage, "logger-hour");
  snprintf(r->start_utc, sizeof r->start_utc, "2026-11-03T08:00:00Z");
  r->rate_hz = p[0]->rate_hz;
  memcpy(r->channel, p[0]->channel, nc * sizeof *r->channel);
  /* quiet record: the first 2 s of the first passage's record (before its train
   * arrives), repeated; every block shifted to go on from the level where the one
   * before ended, as a logger's channel does, and each record's own drift (a line
   * through the means of its first and last 2 s) taken off, so that the drift added
   * below is the record's only one */
  size_t at = 0, quiet = (size_t)(2.0 * r->rate_hz);
  double *last = calloc(nc, sizeof *last), *lead = calloc(nc, sizeof *lead),
         *slope = calloc(nc, sizeof *slope);
  CHECK(last != NULL && lead != NULL && slope != NULL);
  if (!last || !lead || !slope) goto done;
  for (int i = 0; i <= 3; i++) {
    own_drift(p[0], quiet, quiet, lead, slope);
    for (size_t k = 0; k < gap; k++, at++)
      for (size_t c = 0; c < nc; c++)
        r->ue[at * nc + c] =
            p[0]->ue[(k % quiet) * nc + c] - lead[c] - slope[c] * (double)(k % quiet) + last[c];
    for (size_t c = 0; c < nc; c++)
      last[c] = r->ue[(at - 1) * nc + c];
    if (i == 3) break;
    off[i] = at;
    own_drift(p[i], quiet, p[i]->n_samples, lead, slope);
    for (size_t k = 0; k < p[i]->n_samples; k++, at++)
      for (size_t c = 0; c < nc; c++)
        r->ue[at * nc + c] = p[i]->ue[k * nc + c] - lead[c] - slope[c] * (double)k + last[c];
    for (size_t c = 0; c < nc; c++)
      last[c] = r->ue[(at - 1) * nc + c];
  }
  free(lead);
  free(slope);
  free(last);
  sw_split_options_t so;
  sw_split_options_default(&so);
  sw_index_range_t *seg = NULL;
  size_t ns = 0;
  CHECK(sw_record_split(&ctx, r, &so, &seg, &ns) == SW_OK);
  CHECK(ns == 3);
  for (size_t i = 0; i < ns && i < 3; i++) {
    /* the range holds the passage's record from where the first axle reaches the
     * bridge to where the last leaves it, with 8 s of quiet record before */
    double t_on = (double)off[i] / r->rate_hz + tr[i].t_enter_s,
           t_off = (double)off[i] / r->rate_hz + tr[i].t_leave_s;
    double b = (double)seg[i].begin / r->rate_hz, e = (double)seg[i].end / r->rate_hz;
    printf("split: passage %zu in %.1f-%.1f s, range %.1f-%.1f s\n", i + 1, t_on, t_off, b, e);
    CHECK(b <= t_on - 8.0);
    CHECK(e >= t_off + 8.0);
    sw_record_t *sub = NULL;
    CHECK_SETUP(sw_record_slice(&ctx, r, seg[i].begin, seg[i].end, "sub", &sub), ctx.msg);
    sw_passage_features_t *f = NULL, *f0 = NULL;
    CHECK(sw_extract_features(&ctx, ex, sub, SW_PERIOD_UNIT_MONTH, &f) == SW_OK);
    CHECK(sw_extract_features(&ctx, ex, p[i], SW_PERIOD_UNIT_MONTH, &f0) == SW_OK);
    if (f && f0) {
      CHECK_STR(f->train, f0->train);
      CHECK_REL(f->speed_mps, v[i], 0.005);
    }
    sw_features_destroy(f);
    sw_features_destroy(f0);
    sw_record_destroy(sub);
  }
  free(seg);
  /* a thermal drift of 0.05 ue/s (180 ue an hour) and a swing of 3 ue over 10
   * minutes on every gauge: the quiet level follows them, to the record's ends too,
   * where no false passage appears */
  for (size_t k = 0; k < r->n_samples; k++)
    for (size_t c = 0; c < nc; c++) {
      double t = (double)k / r->rate_hz;
      r->ue[k * nc + c] += 0.05 * t + 3.0 * sin(2 * 3.14159265358979 * t / 600.0 + (double)c);
    }
  CHECK(sw_record_split(&ctx, r, &so, &seg, &ns) == SW_OK);
  CHECK(ns == 3);
  for (size_t i = 0; i < ns; i++)
    printf("drift: range %.1f-%.1f s\n", (double)seg[i].begin / r->rate_hz, (double)seg[i].end / r->rate_hz);
  free(seg);
  /* cut 3 s after the third train reaches the span */
  r->n_samples = off[2] + (size_t)((tr[2].t_enter_s + 3.0) * r->rate_hz);
  CHECK(sw_record_split(&ctx, r, &so, &seg, &ns) == SW_OK);
  CHECK(ns == 3);
  if (ns == 3) {
    CHECK(seg[2].end == r->n_samples);
    sw_record_t *sub = NULL;
    CHECK_SETUP(sw_record_slice(&ctx, r, seg[2].begin, seg[2].end, "cut", &sub), ctx.msg);
    sw_passage_features_t *f = NULL;
    CHECK(sw_extract_features(&ctx, ex, sub, SW_PERIOD_UNIT_MONTH, &f) == SW_EDATA);
    CHECK_CONTAINS(ctx.msg, "on the span at the end of the record");
    sw_features_destroy(f);
    sw_record_destroy(sub);
  }
  free(seg);
  /* a record of one passage (under two minutes) is one range, the whole */
  CHECK(sw_record_split(&ctx, p[0], &so, &seg, &ns) == SW_OK);
  CHECK(ns == 1 && seg[0].begin == 0 && seg[0].end == p[0]->n_samples);
  free(seg);
done:
  sw_record_destroy(r);
  for (int i = 0; i < 3; i++)
    sw_record_destroy(p[i]);
}

int main(void) {
  sw_ctx_init(&ctx);
  if (sw_config_load_preset(&ctx, "yang-zhuang", &cfg) != SW_OK ||
      sw_train_library_load(&ctx, &lib) != SW_OK ||
      sw_bridge_model_create(&ctx, cfg, NULL, 0, &model) != SW_OK ||
      sw_profile_create(&ctx, SW_SPECTRUM_TBT3352, 2, 80, -1600, 1700, 0.1, 1, &prof) != SW_OK) {
    fprintf(stderr, "setup: %s\n", ctx.msg);
    return 1;
  }
  sw_feature_options_t fo;
  sw_feature_options_default(&fo);
  if (sw_extractor_create(&ctx, model, lib, &fo, 20000, &ex) != SW_OK) {
    fprintf(stderr, "extractor: %s\n", ctx.msg);
    return 1;
  }
  test_trains();
  test_free_vibration();
  test_faults();
  test_rejections();
  test_reversed_gauges();
  test_aux_channels();
  test_split();
  sw_extractor_destroy(ex);
  sw_profile_destroy(prof);
  sw_bridge_model_destroy(model);
  sw_train_library_destroy(lib);
  sw_config_destroy(cfg);
  return check_summary();
}
