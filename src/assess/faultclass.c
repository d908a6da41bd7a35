/* Gauge fault or degradation (issue 24): what a stiffness loss of a finding's α and
 * zone must also do to the rest of the span — lower the first frequency, raise the
 * deflection, change the strain mode as the calibration says, strain a second gauge
 * at the same section — against what the period measured, and the class of the
 * finding from the lines that can tell the two apart. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "assess-private.h"
#include "sw_assess.h"

/* the two-sided 95 % normal quantile: an α interval's half-width over 1.96 is its σ */
#define Z95 1.96

const char *sw_finding_class_name(sw_finding_class_t c) {
  switch (c) {
  case SW_FINDING_DEGRADATION: return "degradation";
  case SW_FINDING_GAUGE_FAULT: return "possible gauge fault";
  case SW_FINDING_UNDECIDED:
  default: return "undecided";
  }
}

/* Linear interpolation of y over the calibrated degrees of c, (0, 0) prepended;
 * NAN beyond the last degree or without the values. */
static double curve_at(const sw_degree_curve_t *c, const double *y, double alpha_pct) {
  if (!c || c->n_global == 0 || !isfinite(alpha_pct) || alpha_pct < 0) return NAN;
  double a0 = 0, y0 = 0;
  for (size_t k = 0; k < c->n_global; k++) {
    double a1 = c->alpha_pct[k], y1 = y[k];
    if (alpha_pct <= a1 + 1e-9) {
      if (!isfinite(y1)) return NAN;
      return a1 > a0 ? y0 + (y1 - y0) * (alpha_pct - a0) / (a1 - a0) : y1;
    }
    a0 = a1, y0 = y1;
  }
  return NAN;
}

double sw_degree_curve_f1_change(const sw_degree_curve_t *c, double alpha_pct) {
  return c ? curve_at(c, c->f1_change_pct, alpha_pct) : NAN;
}

double sw_degree_curve_dmax_change(const sw_degree_curve_t *c, double alpha_pct) {
  return c ? curve_at(c, c->dmax_change_pct, alpha_pct) : NAN;
}

double sw_degree_curve_alpha_resolvable(const sw_degree_curve_t *c, double sigma_pct, double separation_z) {
  if (!c || c->n_global == 0 || !(sigma_pct > 0) || !(separation_z > 0)) return NAN;
  double need = separation_z * sigma_pct, a0 = 0, y0 = 0;
  for (size_t k = 0; k < c->n_global; k++) {
    double a1 = c->alpha_pct[k], y1 = fabs(c->f1_change_pct[k]);
    if (!isfinite(y1)) return NAN;
    if (y1 >= need) return y1 > y0 ? a0 + (a1 - a0) * (need - y0) / (y1 - y0) : a1;
    a0 = a1, y0 = y1;
  }
  return NAN;
}

/* A line's z-scores, whether it resolves the two hypotheses, and its share of the
 * log-likelihood ratio (Gaussian: the degradation's prediction with σ, the
 * alternative with σ_obs). */
static double line_score(sw_evidence_line_t *l, double separation_z) {
  l->resolvable = l->weighed = false;
  l->z_predicted = l->z_alt = NAN;
  if (!l->available) return 0;
  if (!(l->sigma_obs > 0) || !isfinite(l->observed) || !isfinite(l->predicted)) {
    l->available = false;
    return 0;
  }
  if (!(l->sigma >= l->sigma_obs)) l->sigma = l->sigma_obs;
  l->z_predicted = (l->observed - l->predicted) / l->sigma;
  if (!isfinite(l->alt)) return 0;
  l->z_alt = (l->observed - l->alt) / l->sigma_obs;
  l->resolvable = fabs(l->predicted - l->alt) >= separation_z * l->sigma_obs;
  l->weighed = l->independent && l->resolvable;
  if (!l->weighed) return 0;
  return 0.5 * (l->z_alt * l->z_alt - l->z_predicted * l->z_predicted) + log(l->sigma_obs / l->sigma);
}

sw_finding_class_t sw_fault_classify(sw_fault_evidence_t *e, double separation_z) {
  sw_evidence_line_t *line[] = {&e->frequency, &e->deflection, &e->strain_mode, &e->redundant};
  size_t weighed = 0;
  e->log_ratio = 0;
  for (size_t i = 0; i < sizeof line / sizeof *line; i++) {
    e->log_ratio += line_score(line[i], separation_z);
    weighed += line[i]->weighed;
  }
  if (!weighed) {
    e->log_ratio = NAN;
    e->cls = SW_FINDING_UNDECIDED;
  } else
    e->cls = e->log_ratio > 0 ? SW_FINDING_DEGRADATION : SW_FINDING_GAUGE_FAULT;
  return e->cls;
}

/* σ of a prediction from the finding's α interval: its 95 % ends mapped through f */
static double alpha_sigma(double (*f)(const sw_degree_curve_t *, double), const sw_degree_curve_t *c,
                          const sw_damage_finding_t *d) {
  double lo = f(c, d->alpha_lo_pct), hi = f(c, d->alpha_hi_pct);
  return isfinite(lo) && isfinite(hi) ? fabs(hi - lo) / (2 * Z95) : 0;
}

static double beta_at(const sw_degree_curve_t *c, double alpha_pct) {
  return c->beta_fit.n && isfinite(alpha_pct) ? sw_beta_eval(&c->beta_fit, alpha_pct) : NAN;
}

static double change_at(const sw_degree_curve_t *c, double alpha_pct) {
  return c->change_fit.n && isfinite(alpha_pct) ? sw_beta_eval(&c->change_fit, alpha_pct) : NAN;
}

/* The first frequency: the model's drop for the zone at α against the period's
 * change (temperature-normalised when the summary is), no change the alternative. */
static void frequency_line(const sw_span_assessment_t *a, const sw_degree_curve_t *c,
                           const sw_damage_finding_t *d, sw_evidence_line_t *l) {
  const sw_frequency_summary_t *f = &a->freq;
  if (!a->have_frequency || f->base_n < 3 || !isfinite(f->change_se) || !c || !c->n_global) return;
  l->predicted = sw_degree_curve_f1_change(c, d->alpha_pct);
  double sp = alpha_sigma(sw_degree_curve_f1_change, c, d);
  l->observed = 100 * f->change;
  l->sigma_obs = 100 * f->change_se;
  l->sigma = sqrt(l->sigma_obs * l->sigma_obs + sp * sp);
  l->alt = 0;
  l->independent = true;
  l->available = isfinite(l->predicted);
}

/* The deflection from strain: the model's rise against the period's; made of the
 * same gauges' strain (a gauge's gain moves it as a real zone would), so shown but
 * not weighed. */
static void deflection_line(const sw_span_assessment_t *a, const sw_degree_curve_t *c,
                            const sw_damage_finding_t *d, sw_evidence_line_t *l) {
  if (!c || !c->n_global || !isfinite(a->d_max_m) || !(a->d_max_base_m > 0) || !(a->d_max_se > 0)) return;
  l->predicted = sw_degree_curve_dmax_change(c, d->alpha_pct);
  double sp = alpha_sigma(sw_degree_curve_dmax_change, c, d);
  l->observed = 100 * (a->d_max_m / a->d_max_base_m - 1);
  l->sigma_obs = 100 * a->d_max_se / a->d_max_base_m;
  l->sigma = sqrt(l->sigma_obs * l->sigma_obs + sp * sp);
  l->alt = 0;
  l->independent = false;
  l->available = isfinite(l->predicted);
}

/* The strain mode: β the calibration gives for α against the measured β; a gain of
 * the gauge scales its free vibration as its quasi-static strain, so the
 * alternative is β equal to the strain change. */
static void strain_mode_line(const sw_span_calibration_t *cal, const sw_location_sensor_t *ls,
                             const sw_degree_curve_t *c, const sw_damage_finding_t *d,
                             sw_evidence_line_t *l) {
  if (!c || !isfinite(d->beta_pct) || !(d->beta_sigma_pct > 0) || !isfinite(ls->se) ||
      strcmp(d->beta_reference, c->reference) != 0)
    return;
  l->predicted = beta_at(c, d->alpha_pct);
  double sp = alpha_sigma(beta_at, c, d), sm = cal->model_sigma_pct, rms = c->beta_fit.rms;
  l->observed = d->beta_pct;
  l->alt = 100 * ls->change;
  l->sigma_obs = sqrt(d->beta_sigma_pct * d->beta_sigma_pct + 1e4 * ls->se * ls->se);
  l->sigma = sqrt(l->sigma_obs * l->sigma_obs + sp * sp + sm * sm + rms * rms);
  l->independent = true;
  l->available = isfinite(l->predicted);
}

/* The nearest other judged gauge within `within` of the finding's section, or
 * SIZE_MAX. */
static size_t redundant_gauge(const sw_span_model_t *sp, const sw_location_t *loc, size_t j, double x_m,
                              double within) {
  size_t best = SIZE_MAX;
  double best_d = INFINITY;
  for (size_t i = 0; i < loc->n_sensors && isfinite(x_m); i++) {
    const sw_location_sensor_t *r = &loc->sensor[i];
    int m = sw_span_sensor_index(sp, r->id);
    if (i == j || m < 0 || r->faulty || !isfinite(r->change) || !isfinite(r->se)) continue;
    double dist = fabs(sp->sensors[m]->x_m - x_m);
    if (dist <= within && dist < best_d) best = i, best_d = dist;
  }
  return best;
}

/* A second gauge at the same section: the strain change its own calibration curve
 * gives for the zone at α, against what it measured; unchanged under a fault of the
 * finding's gauge. */
static void redundant_line(const sw_span_model_t *sp, const sw_span_calibration_t *cal,
                           const sw_condition_rules_t *rules, const sw_span_assessment_t *a,
                           const sw_damage_finding_t *d, sw_fault_evidence_t *e) {
  const sw_location_t *loc = &a->location;
  size_t r = redundant_gauge(sp, loc, d->sensor, d->x_m, rules->redundant_within_m);
  if (r == SIZE_MAX) return;
  const sw_location_sensor_t *rs = &loc->sensor[r];
  snprintf(e->redundant_id, sizeof e->redundant_id, "%s", rs->id);
  const sw_degree_curve_t *c = sw_span_calibration_curve(cal, rs->id);
  if (!c || !c->change_fit.n) c = sw_span_calibration_curve(cal, loc->sensor[d->sensor].id);
  if (!c || !c->change_fit.n) return;
  sw_evidence_line_t *l = &e->redundant;
  l->predicted = change_at(c, d->alpha_pct);
  double spa = alpha_sigma(change_at, c, d), sm = cal->model_sigma_pct;
  l->observed = 100 * rs->change;
  l->sigma_obs = 100 * rs->se;
  l->sigma = sqrt(l->sigma_obs * l->sigma_obs + spa * spa + sm * sm);
  l->alt = 0;
  l->independent = true;
  l->available = isfinite(l->predicted);
}

void assess_fault_evidence(const sw_span_model_t *sp, const sw_span_calibration_t *cal,
                           const sw_condition_rules_t *rules, const sw_span_assessment_t *a,
                           sw_damage_finding_t *d) {
  sw_fault_evidence_t *e = &d->evidence;
  memset(e, 0, sizeof *e);
  sw_evidence_line_t *line[] = {&e->frequency, &e->deflection, &e->strain_mode, &e->redundant};
  for (size_t i = 0; i < sizeof line / sizeof *line; i++) {
    sw_evidence_line_t *l = line[i];
    l->predicted = l->alt = l->observed = l->sigma_obs = l->sigma = l->z_predicted = l->z_alt = NAN;
  }
  e->alpha_resolvable_pct = e->log_ratio = NAN;
  const sw_location_sensor_t *ls = &a->location.sensor[d->sensor];
  const sw_degree_curve_t *c = cal ? sw_span_calibration_curve(cal, ls->id) : NULL;
  if (c && isfinite(d->alpha_pct)) {
    frequency_line(a, c, d, &e->frequency);
    deflection_line(a, c, d, &e->deflection);
    strain_mode_line(cal, ls, c, d, &e->strain_mode);
    redundant_line(sp, cal, rules, a, d, e);
  } else if (cal && isfinite(d->x_m)) {
    /* without α nothing is predicted, but the layout may still name the second gauge */
    size_t r = redundant_gauge(sp, &a->location, d->sensor, d->x_m, rules->redundant_within_m);
    if (r != SIZE_MAX) snprintf(e->redundant_id, sizeof e->redundant_id, "%s", a->location.sensor[r].id);
  }
  /* the frequency's resolution where its line can be had (a baseline of 3 passages at least) */
  if (c && a->have_frequency && a->freq.base_n >= 3 && isfinite(a->freq.change_se))
    e->alpha_resolvable_pct =
        sw_degree_curve_alpha_resolvable(c, 100 * a->freq.change_se, rules->fault_separation_z);
  sw_fault_classify(e, rules->fault_separation_z);
}
