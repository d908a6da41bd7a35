/* Gauge fault or degradation (issue 24): the calibration's first-frequency change of
 * a degraded zone against Rayleigh's first-order perturbation of a simply supported
 * beam, the interpolation and the smallest resolvable degree on a curve worked out by
 * hand, the class from lines of evidence (z-scores, resolvability, the Gaussian
 * log-likelihood ratio), and the span's condition from the classes. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "sw_assess.h"
#include "sw_config.h"
#include "sw_model.h"

/* EI of the plates with the bottom plate's modulus times bottom_factor, about their
 * own neutral axis (summed here, not by sw_section_compute) */
static double plates_EI(const sw_cfg_section_t *s, double bottom_factor) {
  double EA = 0, ES = 0, EI = 0;
  for (unsigned i = 0; i < s->plates_count; i++) {
    const sw_cfg_plate_t *p = &s->plates[i];
    double E = p->E_Pa * (p->role == SW_PLATE_BOTTOM ? bottom_factor : 1);
    EA += E * p->width_m * p->thickness_m;
    ES += E * p->width_m * p->thickness_m * p->z_m;
  }
  double zna = ES / EA;
  for (unsigned i = 0; i < s->plates_count; i++) {
    const sw_cfg_plate_t *p = &s->plates[i];
    double E = p->E_Pa * (p->role == SW_PLATE_BOTTOM ? bottom_factor : 1), t = p->thickness_m;
    EI += E * p->width_m * t * (t * t / 12 + (p->z_m - zna) * (p->z_m - zna));
  }
  return EI;
}

/* ∫ sin²(πx/L) dx from a to b */
static double sin2_integral(double L, double a, double b) {
  double F_b = b / 2 - L / (4 * SW_PI) * sin(2 * SW_PI * b / L),
         F_a = a / 2 - L / (4 * SW_PI) * sin(2 * SW_PI * a / L);
  return F_b - F_a;
}

/* The calibration's f1 change of a 1 m zone centred on S05 (4.3 m) and S16 (15.3 m)
 * of the preset's span 2 (31.5 m), degrees 2 ... 10 %, against the first-order
 * perturbation of the first mode of a simply supported beam, mode w = sin(πx/L), EI
 * lowered by ε over the zone, share = ∫_zone sin² / ∫_span sin² = (2/L) ∫_zone sin²(πx/L):
 * - Rayleigh's quotient on the strain energy (the mode's curvature held):
 *     δ(ω²)/ω² = −ε share, δf/f = √(1 − ε share) − 1 ≈ −½ ε share;
 *   its error is of first order in ε (the curvature inside a softer zone grows by
 *   1/(1 − ε)), so it is checked to 1.2 ε relative and the 1 % below;
 * - the same on the complementary energy (the span is statically determinate: the
 *   mode's moment M ∝ sin(πx/L) is held, the flexibility ∫ M²/EI grows by
 *   ε/(1 − ε) share): f_d/f_h = (1 + share ε/(1 − ε))^(−1/2), to 1 % (the girder's
 *   free overhangs of 0.55 m carry mass but no moment, the FE mode is not quite the
 *   sine near the bearings).
 * Only two sensors are kept so the calibration builds 2 × 5 models. */
static void test_frequency_prediction(void) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_config_t *cfg = NULL;
  CHECK(sw_config_load_preset(&ctx, "yang-zhuang", &cfg) == SW_OK);
  if (!cfg) return;
  sw_cfg_sensor_t *all = cfg->sensors;
  unsigned n_all = cfg->sensors_count;
  sw_cfg_sensor_t keep[2];
  unsigned n = 0;
  for (unsigned i = 0; i < n_all && n < 2; i++)
    if (strcmp(all[i].id, "S05") == 0 || strcmp(all[i].id, "S16") == 0) keep[n++] = all[i];
  CHECK(n == 2);
  cfg->sensors = keep;
  cfg->sensors_count = n;
  sw_cfg_calibration_t opt = {2, 10, 2, 1.0, 2, 0.5};
  sw_span_calibration_t cal;
  CHECK(sw_calibrate_degrees(&ctx, cfg, 2, &opt, 1, NULL, NULL, &cal) == SW_OK);
  const double L = cfg->bridge.spans[1].span_m, EI_h = plates_EI(&cfg->bridge.section, 1);
  CHECK_ABS(L, 31.5, 0);
  for (size_t i = 0; i < cal.n_curves; i++) {
    const sw_degree_curve_t *c = &cal.curve[i];
    CHECK(c->n_global == 5);
    double share = 2 / L * sin2_integral(L, c->x_m - 0.5, c->x_m + 0.5);
    for (size_t k = 0; k < c->n_global; k++) {
      double eps = 1 - plates_EI(&cfg->bridge.section, 1 - c->alpha_pct[k] / 100) / EI_h;
      double stiffness = 100 * (sqrt(1 - eps * share) - 1);
      double flexibility = 100 * (1 / sqrt(1 + share * eps / (1 - eps)) - 1);
      CHECK_REL(c->f1_change_pct[k], stiffness, 1.2 * eps + 0.01);
      CHECK_REL(c->f1_change_pct[k], flexibility, 0.01);
      /* a stiffness loss lowers f1 and raises the deflection */
      CHECK(c->f1_change_pct[k] < 0 && c->dmax_change_pct[k] > 0);
    }
    /* the interpolation: exact at the degrees, linear between, 0 at 0, none beyond */
    CHECK_ABS(sw_degree_curve_f1_change(c, 4), c->f1_change_pct[1], 1e-12);
    CHECK_ABS(sw_degree_curve_f1_change(c, 5), 0.5 * (c->f1_change_pct[1] + c->f1_change_pct[2]), 1e-12);
    CHECK_ABS(sw_degree_curve_f1_change(c, 1), 0.5 * c->f1_change_pct[0], 1e-12);
    CHECK(isnan(sw_degree_curve_f1_change(c, 12)));
    CHECK_ABS(sw_degree_curve_dmax_change(c, 10), c->dmax_change_pct[4], 1e-12);
  }
  /* mid-span's zone moves f1 more than one near the bearing (sin² 0.98 against 0.16) */
  if (cal.n_curves == 2) CHECK(cal.curve[1].f1_change_pct[4] < 3 * cal.curve[0].f1_change_pct[4]);
  /* the JSON keeps the predictions */
  char *text = sw_span_calibration_to_json(&cal);
  sw_span_calibration_t back;
  CHECK(text && sw_span_calibration_from_json(&ctx, text, &back) == SW_OK);
  if (text && back.n_curves == cal.n_curves) {
    for (size_t i = 0; i < cal.n_curves; i++) {
      CHECK(back.curve[i].n_global == cal.curve[i].n_global);
      CHECK(back.curve[i].f1_change_pct[3] == cal.curve[i].f1_change_pct[3]);
      CHECK(back.curve[i].dmax_change_pct[2] == cal.curve[i].dmax_change_pct[2]);
    }
    sw_span_calibration_free(&back);
  }
  free(text);
  /* a calibration stored before issue 24 has none: nothing predicted */
  const char *old = "{\"span\":2,\"model_update\":{},\"curves\":[{\"sensor\":\"S16\",\"x_m\":15.3,"
                    "\"alpha_pct\":[5,10],\"beta_pct\":[1,2],\"strain_change_pct\":[1,2]}]}";
  CHECK(sw_span_calibration_from_json(&ctx, old, &back) == SW_OK);
  CHECK(back.n_curves == 1 && back.curve[0].n_global == 0);
  if (back.n_curves == 1) CHECK(isnan(sw_degree_curve_f1_change(&back.curve[0], 5)));
  sw_span_calibration_free(&back);
  sw_span_calibration_free(&cal);
  cfg->sensors = all;
  cfg->sensors_count = n_all;
  sw_config_destroy(cfg);
}

/* The smallest resolvable degree on a curve made by hand: f1 change −0.02 α % at
 * α 10, 20, ..., 50; σ 0.1 %, 3.92 σ = 0.392 % is reached at α 19.6 %. */
static void test_alpha_resolvable(void) {
  sw_degree_curve_t c;
  memset(&c, 0, sizeof c);
  c.n = c.n_global = 5;
  for (size_t k = 0; k < 5; k++) {
    c.alpha_pct[k] = 10.0 * (double)(k + 1);
    c.f1_change_pct[k] = -0.02 * c.alpha_pct[k];
  }
  CHECK_ABS(sw_degree_curve_alpha_resolvable(&c, 0.1, 3.92), 19.6, 1e-9);
  /* below the first degree: on the line from (0, 0) */
  CHECK_ABS(sw_degree_curve_alpha_resolvable(&c, 0.01, 3.92), 1.96, 1e-9);
  /* beyond the calibrated range (1.2 % needed, 1 % at 50): none */
  CHECK(isnan(sw_degree_curve_alpha_resolvable(&c, 0.3, 4)));
  CHECK(isnan(sw_degree_curve_alpha_resolvable(&c, NAN, 4)));
  c.n_global = 0;
  CHECK(isnan(sw_degree_curve_alpha_resolvable(&c, 0.1, 3.92)));
}

static sw_evidence_line_t line(double predicted, double alt, double observed, double sigma_obs, double sigma,
                               bool independent) {
  sw_evidence_line_t l = {.available = true,
                          .independent = independent,
                          .predicted = predicted,
                          .alt = alt,
                          .observed = observed,
                          .sigma_obs = sigma_obs,
                          .sigma = sigma};
  return l;
}

static sw_fault_evidence_t empty_evidence(void) {
  sw_fault_evidence_t e;
  memset(&e, 0, sizeof e);
  e.alpha_resolvable_pct = NAN;
  return e;
}

static void test_classify(void) {
  CHECK_STR(sw_finding_class_name(SW_FINDING_DEGRADATION), "degradation");
  CHECK_STR(sw_finding_class_name(SW_FINDING_GAUGE_FAULT), "possible gauge fault");
  CHECK_STR(sw_finding_class_name(SW_FINDING_UNDECIDED), "undecided");
  /* the case: a 37 % degree must lower f1 by 0.68 %, it moved +0.004 % (σ 0.07) */
  sw_fault_evidence_t e = empty_evidence();
  e.frequency = line(-0.68, 0, 0.004, 0.07, 0.071, true);
  CHECK(sw_fault_classify(&e, 3.92) == SW_FINDING_GAUGE_FAULT);
  CHECK_ABS(e.frequency.z_predicted, (0.004 + 0.68) / 0.071, 1e-12);
  CHECK_ABS(e.frequency.z_alt, 0.004 / 0.07, 1e-12);
  CHECK(e.frequency.resolvable && e.frequency.weighed);
  /* the Gaussian log-likelihood ratio of the two: ½ (z_alt² − z_pred²) + ln(σ_obs/σ) */
  double zp = (0.004 + 0.68) / 0.071, za = 0.004 / 0.07;
  CHECK_ABS(e.log_ratio, 0.5 * (za * za - zp * zp) + log(0.07 / 0.071), 1e-12);
  /* a real zone: f1 fell 0.5 % */
  e = empty_evidence();
  e.frequency = line(-0.52, 0, -0.46, 0.062, 0.063, true);
  CHECK(sw_fault_classify(&e, 3.92) == SW_FINDING_DEGRADATION);
  CHECK(e.log_ratio > 0);
  /* just past the midpoint between the predictions, either way */
  e = empty_evidence();
  e.frequency = line(-0.5, 0, -0.26, 0.05, 0.05, true);
  CHECK(sw_fault_classify(&e, 3.92) == SW_FINDING_DEGRADATION);
  e.frequency = line(-0.5, 0, -0.24, 0.05, 0.05, true);
  CHECK(sw_fault_classify(&e, 3.92) == SW_FINDING_GAUGE_FAULT);
  /* a drop below 3.92 σ does not resolve them: undecided, whatever was observed */
  e = empty_evidence();
  e.frequency = line(-0.19, 0, -0.19, 0.05, 0.05, true);
  CHECK(sw_fault_classify(&e, 3.92) == SW_FINDING_UNDECIDED);
  CHECK(!e.frequency.resolvable && !e.frequency.weighed && isnan(e.log_ratio));
  CHECK_ABS(e.frequency.z_predicted, 0, 1e-12);
  CHECK(sw_fault_classify(&e, 3.0) == SW_FINDING_DEGRADATION); /* 3.8 σ apart: resolved at 3 */
  /* a line made of the gauge's own strain (the deflection) is shown, never weighed */
  e = empty_evidence();
  e.deflection = line(1.6, 0, 0, 0.1, 0.1, false);
  CHECK(sw_fault_classify(&e, 3.92) == SW_FINDING_UNDECIDED);
  CHECK(e.deflection.resolvable && !e.deflection.weighed && isfinite(e.deflection.z_alt));
  /* the redundant gauge decides where f1 cannot: unchanged → gauge fault, changed as
   * the zone's degree says → degradation */
  e = empty_evidence();
  e.frequency = line(-0.15, 0, -0.02, 0.065, 0.066, true);
  e.redundant = line(20, 0, 0.8, 0.9, 1.1, true);
  CHECK(sw_fault_classify(&e, 3.92) == SW_FINDING_GAUGE_FAULT);
  e.redundant = line(20, 0, 21, 0.9, 1.1, true);
  CHECK(sw_fault_classify(&e, 3.92) == SW_FINDING_DEGRADATION);
  /* lines that disagree: the stronger one wins (f1 resolves clearly for degradation,
   * the redundant gauge weakly for a fault) */
  e = empty_evidence();
  e.frequency = line(-0.6, 0, -0.6, 0.05, 0.05, true);
  e.redundant = line(5, 0, 2.4, 0.6, 0.6, true);
  CHECK(sw_fault_classify(&e, 3.92) == SW_FINDING_DEGRADATION);
  /* lines not computed or without a standard error count nothing */
  e = empty_evidence();
  e.strain_mode = line(30, 29.8, 32, 0, 0, true);
  CHECK(sw_fault_classify(&e, 3.92) == SW_FINDING_UNDECIDED);
  CHECK(!e.strain_mode.available);
}

/* The span's condition from its findings' classes (sw_condition_of_span). */
static void test_condition(void) {
  sw_condition_rules_t r;
  sw_condition_rules_default(&r);
  CHECK_ABS(r.fault_separation_z, 3.92, 1e-12);
  CHECK_ABS(r.redundant_within_m, 0.1, 0);
  sw_span_assessment_t *a = calloc(1, sizeof *a);
  CHECK(a != NULL);
  if (!a) return;
  a->located = true;
  a->location.n_sensors = 2;
  snprintf(a->location.sensor[0].id, sizeof a->location.sensor[0].id, "S16");
  snprintf(a->location.sensor[1].id, sizeof a->location.sensor[1].id, "S07");
  a->n_findings = 1;
  sw_damage_finding_t *d = &a->finding[0];
  d->sensor = 0;
  d->alpha_pct = 37;
  d->evidence = empty_evidence();
  d->evidence.frequency = line(-0.68, 0, 0.004, 0.07, 0.071, true);
  sw_fault_classify(&d->evidence, r.fault_separation_z);
  char why[1024];
  /* a possible gauge fault: watch, "check gauge S16", not alert however large α */
  CHECK(sw_condition_of_span(&r, a, NULL, why, sizeof why) == SW_CONDITION_WATCH);
  CHECK_CONTAINS(why, "check gauge S16");
  CHECK(strstr(why, "alert level") == NULL);
  /* the same α as degradation: alert */
  d->evidence.frequency = line(-0.68, 0, -0.6, 0.07, 0.071, true);
  sw_fault_classify(&d->evidence, r.fault_separation_z);
  CHECK(sw_condition_of_span(&r, a, NULL, why, sizeof why) == SW_CONDITION_ALERT);
  CHECK_CONTAINS(why, "alert level 25");
  CHECK(strstr(why, "check gauge") == NULL);
  /* undecided: the degree's grade, with the caveat and the smallest resolvable α */
  d->evidence.frequency = line(-0.15, 0, 0, 0.065, 0.066, true);
  d->evidence.alpha_resolvable_pct = 39.4;
  sw_fault_classify(&d->evidence, r.fault_separation_z);
  CHECK(d->evidence.cls == SW_FINDING_UNDECIDED);
  CHECK(sw_condition_of_span(&r, a, NULL, why, sizeof why) == SW_CONDITION_ALERT);
  CHECK_CONTAINS(why, "S16 undecided");
  CHECK_CONTAINS(why, "from a degree of 39 %");
  d->alpha_pct = 12;
  CHECK(sw_condition_of_span(&r, a, NULL, why, sizeof why) == SW_CONDITION_WATCH);
  /* a fault beside a real degradation at another gauge: the degradation's alert stands */
  d->alpha_pct = 37;
  d->evidence.frequency = line(-0.68, 0, 0.004, 0.07, 0.071, true);
  sw_fault_classify(&d->evidence, r.fault_separation_z);
  a->n_findings = 2;
  sw_damage_finding_t *d2 = &a->finding[1];
  d2->sensor = 1;
  d2->alpha_pct = 28;
  d2->evidence = empty_evidence();
  d2->evidence.redundant = line(20, 0, 21, 0.9, 1.1, true);
  snprintf(d2->evidence.redundant_id, sizeof d2->evidence.redundant_id, "S33");
  sw_fault_classify(&d2->evidence, r.fault_separation_z);
  CHECK(sw_condition_of_span(&r, a, NULL, why, sizeof why) == SW_CONDITION_ALERT);
  CHECK_CONTAINS(why, "degradation degree 28.0 %");
  CHECK_CONTAINS(why, "check gauge S16");
  /* a failing normative code check alerts whatever the findings */
  a->n_findings = 1;
  a->n_checks = 1;
  a->checks[0] = (sw_code_check_t){.name = "f1 lower limit", .evaluated = true, .value = 4, .limit = 4.7};
  CHECK(sw_condition_of_span(&r, a, NULL, why, sizeof why) == SW_CONDITION_ALERT);
  CHECK_CONTAINS(why, "f1 lower limit fails");
  free(a);
}

int main(void) {
  test_frequency_prediction();
  test_alpha_resolvable();
  test_classify();
  test_condition();
  return check_summary();
}
