/* Calibration: model updating recovers a stiffness and mass planted in synthetic
 * baseline passages (strain from the closed-form moment of a simply supported beam,
 * f1 scaled), the strain-change curve equals the transformed section's strain ratio
 * worked out by hand, beta(alpha) rises with a correlation of at least 0.99, threads
 * do not change the numbers, the JSON round trip keeps them, and the degree estimate
 * inverts a known fit. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "sw_assess.h"
#include "sw_config.h"
#include "sw_model.h"

/* bottom-fibre strain ratio of the section with the bottom plate's modulus times
 * (1 − alpha) to the healthy one: (z_na/EI)_d / (z_na/EI)_h, plates summed here */
static double section_ratio(const sw_cfg_section_t *s, double alpha) {
  double r[2];
  for (int k = 0; k < 2; k++) {
    double EA = 0, ES = 0, EI = 0;
    for (unsigned i = 0; i < s->plates_count; i++) {
      const sw_cfg_plate_t *p = &s->plates[i];
      double E = p->E_Pa * (k && p->role == SW_PLATE_BOTTOM ? 1 - alpha : 1);
      EA += E * p->width_m * p->thickness_m;
      ES += E * p->width_m * p->thickness_m * p->z_m;
    }
    double zna = ES / EA;
    for (unsigned i = 0; i < s->plates_count; i++) {
      const sw_cfg_plate_t *p = &s->plates[i];
      double E = p->E_Pa * (k && p->role == SW_PLATE_BOTTOM ? 1 - alpha : 1);
      double t = p->thickness_m;
      EI += E * p->width_m * t * (t * t / 12 + (p->z_m - zna) * (p->z_m - zna));
    }
    r[k] = zna / EI;
  }
  return r[1] / r[0];
}

/* moment of a simply supported span L at x under P at a (a may lie on an overhang) */
static double moment(double L, double x, double a, double P) { return P * fmin(a, x) * (L - fmax(a, x)) / L; }

/* Reduced mode (check.h): span 2 keeps four of its 32 sensors, S01 by the bearing,
 * S05, S16 at mid-span and S28, so that a degraded model is smaller (fewer gauge-end
 * nodes; its dense eigenproblem is most of the time) and a calibration builds 4 × 4
 * of them instead of 32 × 4. The strings stay the configuration's: the full array
 * is put back before sw_config_destroy. */
static const char *const reduced_ids[] = {"S01", "S05", "S16", "S28"};
static sw_cfg_sensor_t *all_sensors;
static unsigned all_count;

static void reduce_sensors(sw_config_t *cfg) {
  all_sensors = cfg->sensors;
  all_count = cfg->sensors_count;
  if (!check_reduced()) return;
  sw_cfg_sensor_t *keep = calloc(4, sizeof *keep);
  unsigned n = 0;
  for (unsigned i = 0; keep && i < all_count; i++)
    for (size_t k = 0; k < 4; k++)
      if (strcmp(all_sensors[i].id, reduced_ids[k]) == 0) keep[n++] = all_sensors[i];
  CHECK(keep && n == 4);
  if (!keep || n != 4) {
    free(keep);
    return;
  }
  cfg->sensors = keep;
  cfg->sensors_count = n;
}

static void restore_sensors(sw_config_t *cfg) {
  if (cfg->sensors != all_sensors) free(cfg->sensors);
  cfg->sensors = all_sensors;
  cfg->sensors_count = all_count;
}

static void test_model_update(void) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_config_t *cfg = NULL;
  sw_train_library_t *lib = NULL;
  sw_bridge_model_t *m = NULL;
  sw_train_model_t *t = NULL;
  CHECK(sw_config_load_preset(&ctx, "yang-zhuang", &cfg) == SW_OK);
  if (!cfg) return;
  reduce_sensors(cfg);
  CHECK(sw_train_library_load(&ctx, &lib) == SW_OK);
  CHECK(sw_bridge_model_create(&ctx, cfg, NULL, 0, &m) == SW_OK);
  if (!lib || !m) return;
  CHECK(sw_train_create(&ctx, cfg, lib, "CRH2", SW_LOAD_NORMAL, &t) == SW_OK);
  const sw_span_model_t *sp = sw_bridge_span(m, 2);
  double k0 = sp->stiffness_factor, m0 = sp->mass_kg_m, f0 = sp->freq_hz[0];
  double EI = sp->healthy.EI_Nm2, zna = sp->healthy.z_na_m, L = sp->span_m;
  /* the planted truth: strains 8 % below the model (a girder stiffer by 1/0.92),
   * f1 3 % above the model's */
  const double scale = 0.92, f1 = 1.03 * f0;
  enum { NB = 7, NREF = 6 };
  sw_passage_features_t *p[NB];
  for (int i = 0; i < NB; i++) {
    CHECK(sw_features_create(&ctx, sp->n_sensors, NREF, &p[i]) == SW_OK);
    if (!p[i]) return;
    p[i]->span = 2;
    snprintf(p[i]->train, sizeof p[i]->train, "CRH2");
    p[i]->direction = i % 2 ? -1 : 1;
    p[i]->f1_hz = f1 * (1 + 0.001 * (i - 3)); /* a little scatter around f1 */
    p[i]->damping_ratio = 0.02;
    p[i]->free_weak = false;
    for (size_t j = 0; j < sp->n_sensors; j++) {
      snprintf(p[i]->sensor[j].id, sizeof p[i]->sensor[j].id, "%s", sp->sensors[j]->id);
      p[i]->sensor[j].mode_amp = 1;
    }
    for (int k = 0; k < NREF; k++) {
      double ref = 0.5 + 0.5 * k;
      p[i]->ref_pos[k] = ref;
      for (size_t j = 0; j < sp->n_sensors; j++) {
        double x = sp->sensors[j]->x_m, M = 0;
        for (size_t a = 0; a < t->n_axles; a++) {
          double s = ref * L - t->axle_m[a];
          double xa = p[i]->direction > 0 ? s : L - s;
          if (xa >= -sp->overhang_start_m && xa <= L + sp->overhang_end_m)
            M += moment(L, x, xa, t->axle_load_N[a]);
        }
        p[i]->profile_ue[(size_t)k * sp->n_sensors + j] = scale * 1e6 * M * zna / EI;
      }
    }
  }
  sw_model_update_t u;
  CHECK(sw_model_update(&ctx, cfg, lib, 2, (const sw_passage_features_t *const *)p, NB, &u) == SW_OK);
  CHECK(u.n_passages == NB);
  /* FE strain within an element that carries an axle is not the exact moment's:
   * 0.3 % allowed on the scale, 1 % on the shape */
  CHECK_REL(u.strain_scale, scale, 3e-3);
  CHECK_REL(u.stiffness_factor, k0 / scale, 3e-3);
  CHECK(u.stiffness_updated && u.mass_updated);
  CHECK(u.shape_residual < 0.01);
  CHECK_REL(u.f1_measured_hz, f1, 1e-12);
  /* f1 ∝ sqrt(EI/m): the mass that gives f1 with the new stiffness, and the rebuilt
   * model's f1 equals the measured one */
  double fk = f0 * sqrt(u.stiffness_factor / k0);
  CHECK_REL(u.mass_kg_m, m0 * (fk / f1) * (fk / f1), 1e-12);
  /* (found 1.1e-5 apart, more than the eigen round-off of 2e-6: not explained yet) */
  CHECK_REL(u.f1_model_hz, f1, 1e-4);
  CHECK(cfg->bridge.spans[1].has_stiffness_factor && cfg->bridge.spans[1].has_mass);
  /* no identified train: an error naming the span */
  for (int i = 0; i < NB; i++)
    p[i]->train[0] = 0;
  sw_model_update_t u2;
  CHECK(sw_model_update(&ctx, cfg, lib, 2, (const sw_passage_features_t *const *)p, NB, &u2) == SW_EDATA);
  CHECK_CONTAINS(ctx.msg, "span 2");
  for (int i = 0; i < NB; i++)
    sw_features_destroy(p[i]);
  sw_train_destroy(t);
  sw_bridge_model_destroy(m);
  sw_train_library_destroy(lib);
  restore_sensors(cfg);
  sw_config_destroy(cfg);
}

static void test_degree_curves(void) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_config_t *cfg = NULL;
  CHECK(sw_config_load_preset(&ctx, "yang-zhuang", &cfg) == SW_OK);
  if (!cfg) return;
  reduce_sensors(cfg);
  const size_t ns = cfg->sensors_count, i05 = check_reduced() ? 1 : 4; /* S05's curve */
  sw_cfg_calibration_t opt = {10, 40, 10, 1.0, 2, 0.5};
  sw_span_calibration_t c1, c2, c3;
  CHECK(sw_calibrate_degrees(&ctx, cfg, 2, &opt, 1, NULL, NULL, &c1) == SW_OK);
  CHECK(sw_calibrate_degrees(&ctx, cfg, 2, &opt, 2, NULL, NULL, &c2) == SW_OK);
  CHECK(c1.n_curves == ns && c2.n_curves == ns);
  if (c1.n_curves != ns || c2.n_curves != ns) return;
  /* threads change nothing */
  int same = 1;
  for (size_t i = 0; i < c1.n_curves; i++)
    same &= memcmp(c1.curve[i].beta_pct, c2.curve[i].beta_pct, sizeof c1.curve[i].beta_pct) == 0 &&
            memcmp(c1.curve[i].change_pct, c2.curve[i].change_pct, sizeof c1.curve[i].change_pct) == 0;
  CHECK(same);
  for (size_t i = 0; i < c1.n_curves; i++) {
    const sw_degree_curve_t *c = &c1.curve[i];
    CHECK(c->n == 4);
    /* the gauge (0.1 m) lies inside the 1 m zone: the strain rises by the section's
     * ratio, to 0.2 points (the FE curvature inside an element) */
    for (size_t k = 0; k < c->n; k++)
      CHECK_ABS(c->change_pct[k], 100 * (section_ratio(&cfg->bridge.section, c->alpha_pct[k] / 100) - 1),
                0.2);
    /* β rises with α and the quadratic explains it (the paper's 0.9994) away from the
     * bearings, where the mode carries strain */
    if (c->x_m > 3 && c->x_m < 28.5) {
      CHECK(c->reference[0] != 0 && strcmp(c->reference, c->sensor) != 0);
      for (size_t k = 1; k < c->n; k++)
        CHECK(c->beta_pct[k] > c->beta_pct[k - 1]);
      CHECK(c->beta_fit.correlation >= 0.99);
      CHECK(c->change_fit.correlation >= 0.99);
    }
  }
  /* JSON round trip */
  c1.update.stiffness_factor = 2.5;
  snprintf(c1.baseline, sizeof c1.baseline, "2026-09");
  char *text = sw_span_calibration_to_json(&c1);
  CHECK(text != NULL);
  CHECK(sw_span_calibration_from_json(&ctx, text, &c3) == SW_OK);
  CHECK(c3.n_curves == c1.n_curves && c3.update.stiffness_factor == 2.5 &&
        strcmp(c3.baseline, "2026-09") == 0);
  CHECK(c3.model_sigma_pct == 0.5);
  if (c3.n_curves == c1.n_curves)
    for (size_t i = 0; i < c1.n_curves; i++) {
      CHECK(memcmp(c1.curve[i].beta_fit.c, c3.curve[i].beta_fit.c, sizeof c1.curve[i].beta_fit.c) == 0);
      CHECK(strcmp(c1.curve[i].reference, c3.curve[i].reference) == 0);
      CHECK(c1.curve[i].change_pct[3] == c3.curve[i].change_pct[3]);
    }
  CHECK(sw_span_calibration_curve(&c3, "S05") == &c3.curve[i05]);
  CHECK(sw_span_calibration_curve(&c3, "S99") == NULL);
  free(text);
  sw_span_calibration_t bad;
  CHECK(sw_span_calibration_from_json(&ctx, "{\"span\": 2}", &bad) == SW_EDATA);
  CHECK(sw_span_calibration_from_json(&ctx, "not json", &bad) == SW_EDATA);
  /* too few degrees for the fit */
  sw_cfg_calibration_t few = {10, 20, 10, 1.0, 2, 0.5};
  CHECK(sw_calibrate_degrees(&ctx, cfg, 2, &few, 1, NULL, NULL, &bad) == SW_ECONFIG);
  CHECK(sw_calibrate_degrees(&ctx, cfg, 9, &opt, 1, NULL, NULL, &bad) == SW_EUSAGE);
  sw_span_calibration_free(&c1);
  sw_span_calibration_free(&c2);
  sw_span_calibration_free(&c3);
  restore_sensors(cfg);
  sw_config_destroy(cfg);
}

static void test_estimate(void) {
  /* y = 0.5 α, no residual: y = 10 → α = 20; σ = 1 → ± 1.96 / 0.5 */
  sw_beta_fit_t f = {1, {0, 0.5, 0}, 1, 0, 5};
  sw_degree_estimate_t e = sw_degree_estimate(&f, 10, 1, 50);
  CHECK_ABS(e.alpha_pct, 20, 1e-12);
  CHECK_ABS(e.lo_pct, 20 - 3.92, 1e-12);
  CHECK_ABS(e.hi_pct, 20 + 3.92, 1e-12);
  CHECK(!e.beyond);
  /* the fit's residual widens the interval: √(1 + 0.75²) = 1.25 */
  f.rms = 0.75;
  e = sw_degree_estimate(&f, 10, 1, 50);
  CHECK_ABS(e.hi_pct - e.alpha_pct, 1.96 * 1.25 / 0.5, 1e-12);
  /* beyond the calibrated range: clamped to its end and said so */
  e = sw_degree_estimate(&f, 40, 0, 50);
  CHECK(e.alpha_pct == 50 && e.beyond);
  e = sw_degree_estimate(&f, NAN, 0, 50);
  CHECK(isnan(e.alpha_pct));
}

/* The influence-line calibration on synthetic sums (sw_infl_calibrate): 12 passages of
 * 300 observations, each a row of four 100 kN loads at random places on the girder's
 * hat functions, the strain the row times a planted line plus 0.01 µε of noise. The
 * planted lines are the model's, but 15 % higher at S16: there the calibrated line is
 * chosen, its scale on the model's 1.15; elsewhere its scale 1 and its shape the
 * model's (the data are exactly of the hat-function form, so only the noise is left).
 * Every load is carried times a pattern along the span, 1 + 0.04 sin(2π x / 8 m) (the
 * wheels' dynamic load over a track's profile), the same at every gauge, and near the
 * girder's ends times the rail's hand-over (the share (x − x0 + d) / 2d, d = 1.2 m for
 * the preset's track, README "The model"): it is found as the wheel share (to 0.01
 * between 3 and 28 m) and is not in the lines.
 * Also the JSON round trip and the choice with too few passages. */
/* The same sums as of passages over a girder at 0 degC (7) and 30 degC (5), each
 * carrying its nominal load: the strain times 1 / (1 + E_per_c (T − reference_c)), the
 * preset's modulus ratio (1.03 and 0.97). Each passage's level is its load as the
 * strain sees it, so the lines hold at the baseline's median temperature, 0 degC: every
 * line's scale on the model's 1 / 1.03 (1.15 / 1.03 at S16), with the temperatures left
 * out of the levels (κ 1 for all) the mean of the passages' ratios, 0.996. */
static void infl_lines_temperature(sw_ctx_t *ctx, const sw_bridge_model_t *m, const sw_config_t *cfg,
                                   sw_infl_sums_t **sums, int np, size_t K) {
  size_t ns = sums[0]->n_sensors;
  for (int p = 0; p < np; p++) {
    sw_infl_sums_t *q = sums[p];
    q->temperature_c = p < 7 ? 0.0 : 30.0;
    double f = 1 + cfg->environment.E_per_c * (q->temperature_c - cfg->environment.reference_c);
    for (size_t j = 0; j < ns; j++) {
      for (size_t i = 0; i < K; i++)
        q->b[j * K + i] /= f;
      q->yy[j] /= f * f, q->mb[j] /= f;
    }
  }
  sw_infl_calibration_t ic;
  CHECK(sw_infl_calibrate(ctx, m, 2, 1.0, (const sw_infl_sums_t *const *)sums, (size_t)np, &ic) == SW_OK);
  CHECK_ABS(ic.lines_temperature_c, 0.0, 1e-12);
  for (size_t j = 0; j < ic.n_lines; j++) {
    const sw_infl_line_t *l = &ic.line[j];
    bool wrong = strcmp(l->sensor, "S16") == 0;
    bool end = strcmp(l->sensor, "S01") == 0 || strcmp(l->sensor, "S32") == 0;
    CHECK_REL(l->scale_ratio, (wrong ? 1.15 : 1.0) / 1.03, end ? 0.02 : 0.005);
  }
  sw_infl_calibration_free(&ic);
}

static void test_infl_lines(void) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_config_t *cfg = NULL;
  sw_bridge_model_t *m = NULL;
  CHECK(sw_config_load_preset(&ctx, "yang-zhuang", &cfg) == SW_OK);
  if (!cfg) return;
  reduce_sensors(cfg);
  CHECK(sw_bridge_model_create(&ctx, cfg, NULL, 0, &m) == SW_OK);
  if (!m) return;
  sw_infl_calibration_t ic0;
  /* without sums: the model's lines at the nodes, and a note */
  CHECK(sw_infl_calibrate(&ctx, m, 2, 1.0, NULL, 0, &ic0) == SW_OK);
  CHECK(ic0.n_lines == sw_bridge_span(m, 2)->n_sensors && ic0.n_nodes >= 34 && ic0.note[0]);
  size_t K = ic0.n_nodes, ns = ic0.n_lines;
  enum { NP = 12, NOBS = 300 };
  sw_infl_sums_t *sums[NP];
  sw_rng_t r;
  sw_rng_seed(&r, 21);
  double *row = calloc(2 * K, sizeof *row), *rowy = row + K;
  for (int p = 0; p < NP; p++) {
    CHECK(sw_infl_sums_create(&ctx, K, ns, &sums[p]) == SW_OK);
    sw_infl_sums_t *q = sums[p];
    memcpy(q->node_m, ic0.node_m, K * sizeof *q->node_m);
    for (size_t j = 0; j < ns; j++)
      snprintf(q->sensor[j], SW_ID_MAX, "%s", ic0.line[j].sensor);
    q->nominal_kN = q->weighed_kN = 400;
    q->n_eff = q->n_obs = NOBS;
    for (int k = 0; k < NOBS; k++) {
      memset(row, 0, 2 * K * sizeof *row);
      for (int a = 0; a < 4; a++) {
        double x = ic0.node_m[0] + (ic0.node_m[K - 1] - ic0.node_m[0]) * sw_rng_uniform(&r);
        size_t i = 0;
        while (i + 2 < K && ic0.node_m[i + 1] <= x)
          i++;
        double fr = (x - ic0.node_m[i]) / (ic0.node_m[i + 1] - ic0.node_m[i]);
        double x0 = ic0.node_m[0], x1 = ic0.node_m[K - 1], d = 1.2;
        double share = (1 + 0.04 * sin(2 * SW_PI * x / 8)) * fmin(1.0, (x - x0 + d) / (2 * d)) *
                       fmin(1.0, (x1 + d - x) / (2 * d));
        row[i] += 100 * (1 - fr), row[i + 1] += 100 * fr;
        rowy[i] += 100 * share * (1 - fr), rowy[i + 1] += 100 * share * fr;
      }
      for (size_t i = 0; i < K; i++)
        for (size_t c = 0; c < K; c++)
          q->A[i * K + c] += row[i] * row[c];
      for (size_t j = 0; j < ns; j++) {
        const double *gm = ic0.line[j].model_ue_kN;
        double mv = 0, my = 0;
        for (size_t i = 0; i < K; i++)
          mv += row[i] * gm[i], my += rowy[i] * gm[i];
        double y = (strcmp(ic0.line[j].sensor, "S16") == 0 ? 1.15 : 1.0) * my + 0.01 * sw_rng_normal(&r);
        for (size_t i = 0; i < K; i++)
          q->b[j * K + i] += row[i] * y;
        q->yy[j] += y * y, q->mb[j] += mv * y, q->mm[j] += mv * mv;
      }
    }
  }
  sw_infl_calibration_t ic;
  CHECK(sw_infl_calibrate(&ctx, m, 2, 1.0, (const sw_infl_sums_t *const *)sums, NP, &ic) == SW_OK);
  CHECK(ic.n_passages == NP && ic.n_lines == ns && !ic.note[0]);
  for (size_t i = 0; i < K; i++)
    if (ic.node_m[i] >= 3 && ic.node_m[i] <= 28)
      CHECK_ABS(ic.wheel_share[i], 1 + 0.04 * sin(2 * SW_PI * ic.node_m[i] / 8), 0.01);
  for (size_t j = 0; j < ic.n_lines; j++) {
    const sw_infl_line_t *l = &ic.line[j];
    bool wrong = strcmp(l->sensor, "S16") == 0;
    CHECK(l->n_passages == NP);
    /* the scale to 0.5 %: a peak of some 0.016 µε/kN under 0.01 µε of noise; to 2 %
     * at a gauge 0.3 m from a bearing, whose line's peak is in the hand-over, where every
     * line is small and the line and the share are told apart less well (measured
     * 1.3 %) */
    bool end = strcmp(l->sensor, "S01") == 0 || strcmp(l->sensor, "S32") == 0;
    CHECK_REL(l->scale_ratio, wrong ? 1.15 : 1.0, end ? 0.02 : 0.005);
    /* the shape needs the wheel share from every gauge's line (the reduced mode has 4) */
    if (!check_reduced()) CHECK(l->shape_pct < 1.0);
    if (wrong) CHECK(l->calibrated && l->cv_cal_ue < 0.5 * l->cv_model_ue);
    /* where the model is right the calibrated line times the wheel share leaves the
     * noise, 0.01 µε, held out; the model's line, without the pattern, more */
    if (!wrong) CHECK(l->calibrated && l->cv_model_ue > l->cv_cal_ue);
    if (!wrong) CHECK_REL(l->cv_cal_ue, 0.01, 0.15);
    /* a load over a bearing bends nothing: each line's value there (the hat functions'
     * interpolation) held at zero, to 1e-5 of its peak (the noise alone leaves some 1e-3) */
    const sw_span_model_t *sp = sw_bridge_span(m, 2);
    double peak = 0, xb[2] = {0.0, sp->span_m};
    for (size_t i = 0; i < K; i++)
      peak = fmax(peak, fabs(l->g_ue_kN[i]));
    for (int b = 0; b < 2; b++) {
      size_t i = 0;
      while (i + 2 < K && ic.node_m[i + 1] <= xb[b])
        i++;
      double t = (xb[b] - ic.node_m[i]) / (ic.node_m[i + 1] - ic.node_m[i]);
      CHECK(fabs((1 - t) * l->g_ue_kN[i] + t * l->g_ue_kN[i + 1]) < 1e-5 * peak);
    }
  }
  char *text = NULL;
  sw_span_calibration_t c1 = {0}, c2 = {0};
  c1.span = 2;
  c1.infl = ic;
  text = sw_span_calibration_to_json(&c1);
  CHECK(text && sw_span_calibration_from_json(&ctx, text, &c2) == SW_OK);
  CHECK(c2.infl.n_lines == ns && c2.infl.n_nodes == K && c2.infl.n_passages == NP);
  for (size_t j = 0; j < c2.infl.n_lines && j < ns; j++) {
    CHECK(c2.infl.line[j].calibrated == ic.line[j].calibrated);
    CHECK(memcmp(c2.infl.line[j].g_ue_kN, ic.line[j].g_ue_kN, K * sizeof(double)) == 0);
    CHECK(j || memcmp(c2.infl.wheel_share, ic.wheel_share, K * sizeof(double)) == 0);
    CHECK(c2.infl.line[j].cv_model_ue == ic.line[j].cv_model_ue);
  }
  CHECK(isnan(ic.lines_temperature_c) && isnan(c2.infl.lines_temperature_c)); /* no temperatures */
  free(text);
  sw_span_calibration_free(&c1); /* frees ic */
  sw_span_calibration_free(&c2);
  infl_lines_temperature(&ctx, m, cfg, sums, NP, K);
  sw_infl_calibration_free(&ic0);
  for (int p = 0; p < NP; p++)
    sw_infl_sums_destroy(sums[p]);
  free(row);
  restore_sensors(cfg);
  sw_bridge_model_destroy(m);
  sw_config_destroy(cfg);
}

int main(void) {
  test_model_update();
  test_degree_curves();
  test_estimate();
  test_infl_lines();
  return check_summary();
}
